"""``GoToBall`` (``Domains/CyeSoccer``): a Cye that finds the ball and pushes it to the east goal.

A three-state machine: **wander** (towards a random way point, swirling round a random wander
point, avoiding obstacles) until the ball (vision class 3) is seen; **acquire** (swirl to the
ball's far side from the goal at (4.9, 0), then through it) until the swirl node says the kick is
done or the ball is lost; **reset** (new random points; only noise) until the next step decides.
The way points come from Java's unseeded ``new Random()``: here the run context's stream for the
robot; the noise's initial draws come from :attr:`ControlSystemCye.math_random`, its later ones
from ``Random(seed)`` as in Java.
"""

from __future__ import annotations

from tbsim.controllers.clay import (
    b_Close_vv,
    b_NonZero_v,
    b_Not_s,
    v_Avoid_va,
    v_Closest_va,
    v_FixedPoint_,
    v_GlobalPosition_r,
    v_GlobalToEgo_rv,
    v_LinearAttraction_v,
    v_Noise_,
    v_Swirl_vav,
    v_Swirl_vv,
    va_Obstacles_r,
    va_VisualObjects_r,
)
from tbsim.controllers.clay.cye_soccer import (
    b_ResetableBoolean_,
    v_ResetableFixedPoint_,
    v_SteerHeading_r,
    v_SwirlToBall_v,
)
from tbsim.controllers.forage.common import select, state_machine, weighted_sum
from tbsim.cye.control import ControlSystemCye
from tbsim.kernel.control import OK

CYE_RADIUS = 0.445
GOAL = (4.9, 0.0)
MIN_SPEED = 0.25


class GoToBall(ControlSystemCye):
    """Wander, find the ball, swirl behind it and push it towards the east goal."""

    #: reads no dictionary / --set option (see tbsim.plugins.options)
    declared_options = ()

    def _random_point(self) -> tuple[float, float]:
        r = self.random
        x = r.next_double() * 9.0 - 4.5
        return x, r.next_double() * 5.0 - 2.5

    def configure(self) -> None:
        robot = self.robot
        robot.set_obstacle_max_range(3.0)
        robot.set_base_speed(0.65 * robot.MAX_TRANSLATION)
        self.last_state = -1
        self.random = self.context.java_random("CyeSoccer.GoToBall", robot.id)
        pos = v_GlobalPosition_r(robot)
        heading = v_SteerHeading_r(robot)
        obstacles = va_Obstacles_r(robot)
        home_g = v_FixedPoint_(*GOAL)
        home = v_GlobalToEgo_rv(robot, home_g)
        targets = va_VisualObjects_r(3, robot)
        closest = v_Closest_va(targets)
        self.wander_point = v_ResetableFixedPoint_(*self._random_point())
        wander = v_GlobalToEgo_rv(robot, self.wander_point)
        self.way_point = v_ResetableFixedPoint_(*self._random_point())
        way = v_GlobalToEgo_rv(robot, self.way_point)
        tracked = b_ResetableBoolean_(False)
        not_tracked = b_Not_s(tracked)
        waiting = b_ResetableBoolean_(False)
        done = b_ResetableBoolean_(False)
        visible = b_NonZero_v(closest)
        not_visible = b_Not_s(visible)
        close_to_way = b_Close_vv(0.5, pos, self.way_point)
        swirl_wander = v_Swirl_vv(2.0, CYE_RADIUS + 0.22, wander, way)
        to_way = v_LinearAttraction_v(2.0, 0.0, way)
        avoid = v_Avoid_va(1.5, CYE_RADIUS + 0.1, obstacles)
        swirl_target = v_Swirl_vav(2.0, CYE_RADIUS + 0.22, obstacles, closest)
        swirl_ball = v_SwirlToBall_v(pos, closest, home, visible, -0.17, tracked, waiting, done,
                                     heading)
        self.noise = v_Noise_(5, self.math_random, self.seed)
        swirl_noise = v_Swirl_vav(2.0, CYE_RADIUS + 0.1, obstacles, self.noise)
        wander_sum = weighted_sum((avoid, 1.0), (to_way, 2.0), (swirl_noise, 1.0),
                                  (swirl_wander, 1.25))
        acquire = weighted_sum((avoid, 1.0), (swirl_ball, 2.0), (swirl_target, 1.0),
                               (self.noise, 0.05))
        reset = weighted_sum((self.noise, 0.05))
        self.fsa = state_machine((
            (0, visible, 1), (0, close_to_way, 2),
            (1, done, 2), (1, not_tracked, 2),
            (2, not_visible, 0), (2, visible, 1),
        ))
        self.steering = select(self.fsa, {0: wander_sum, 1: acquire, 2: reset})

    def step(self) -> int:
        robot = self.robot
        now = robot.get_time()
        result = self.steering.value(now)
        robot.set_steer_heading(now, result.t)
        r = result.r
        if r < MIN_SPEED and r != 0.0:
            r = MIN_SPEED
        robot.set_speed(now, r)
        state = self.fsa.value(now)
        if state == 2:
            self.wander_point.set_point(*self._random_point())
            self.way_point.set_point(*self._random_point())
            self.last_state = state
        if state == 0:
            robot.set_display_string("wander")
        elif state == 1:
            robot.set_display_string("go to ball")
        return OK
