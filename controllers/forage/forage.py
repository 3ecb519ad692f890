"""``Domains/Forage/forage``: TeamBots' stock forager (forage spec §5), a 3-state Clay team.

Wander (a random heading every 5 s, avoiding obstacles) until a channel-0 object more than
0.75 m from home (0, 0) comes into view; go to the closest one with the gripper armed (trigger
mode); once a channel-0 object is held, carry it home; within 0.4 m of home switch back to
wander, which opens the gripper and drops it. Base speed 0.4 × 0.508 m/s; the turret follows the
steering direction.

At step 0 (t = 0) the cached nodes are stale: heading 0, speed 1.0, turret 0 and fingers 0.0, so
the gripper closes once (kept: it is what the original does). The noise node's initial timer and
heading come from the control system's seeded ``math_random`` (TeamBots: ``Math.random()``), its
later headings from ``Random(seed)`` as in the original.
"""

from __future__ import annotations

from tbsim.controllers.clay import (
    b_Close_vv,
    b_Equal_i,
    b_NonZero_v,
    b_Not_s,
    i_InGripper_r,
    v_Avoid_va,
    v_Closest_va,
    v_FixedPoint_,
    v_GlobalPosition_r,
    v_GlobalToEgo_rv,
    v_LinearAttraction_v,
    v_Noise_,
    v_Swirl_vav,
    va_Add_vav,
    va_FilterOutClose_vva,
    va_Obstacles_r,
    va_Subtract_vav,
    va_VisualObjects_r,
)
from tbsim.controllers.forage.common import (
    N150_MAX_SPEED,
    N150_RADIUS,
    dselect,
    select,
    state_machine,
    weighted_sum,
)
from tbsim.forage.control import ControlSystemMFN150
from tbsim.kernel.control import OK

WANDER, ACQUIRE, DELIVER = 0, 1, 2
DISPLAY = {WANDER: "wander", ACQUIRE: "acquire", DELIVER: "deliver"}
OPEN, TRIGGER, CLOSED = 1.0, -1.0, 0.0


class Forage(ControlSystemMFN150):
    """The Forage domain's ``forage`` control system."""

    #: reads no dictionary / --set option (see tbsim.plugins.options)
    declared_options = ()

    def configure(self) -> None:
        robot = self.robot
        robot.set_obstacle_max_range(3.0)
        robot.set_base_speed(0.4 * N150_MAX_SPEED)
        robot.set_gripper_height(-1, 0)
        robot.set_gripper_fingers(-1, 1)

        pos = v_GlobalPosition_r(robot)
        obstacles = va_Obstacles_r(robot)
        home_g = v_FixedPoint_(0.0, 0.0)
        home = v_GlobalToEgo_rv(robot, home_g)
        targets_ego = va_VisualObjects_r(0, robot)
        targets_g = va_Add_vav(targets_ego, pos)
        targets_away_g = va_FilterOutClose_vva(0.75, home_g, targets_g)
        targets_away = va_Subtract_vav(targets_away_g, pos)
        closest = v_Closest_va(targets_away)
        in_gripper = i_InGripper_r(robot)
        visible = b_NonZero_v(closest)
        not_visible = b_Not_s(visible)
        holding_0 = b_Equal_i(0, in_gripper)
        at_home = b_Close_vv(0.4, pos, home_g)

        avoid = v_Avoid_va(1.5, N150_RADIUS + 0.1, obstacles)
        swirl_target = v_Swirl_vav(2.0, N150_RADIUS + 0.22, obstacles, closest)
        swirl_home = v_Swirl_vav(2.0, N150_RADIUS + 0.22, obstacles, home)
        to_home = v_LinearAttraction_v(0.4, 0.0, home)
        to_target = v_LinearAttraction_v(0.4, 0.0, closest)
        noise = v_Noise_(5, self.math_random, self.seed)
        swirl_noise = v_Swirl_vav(2.0, N150_RADIUS + 0.1, obstacles, noise)

        wander = weighted_sum((avoid, 1.0), (noise, 1.0), (swirl_noise, 1.0))
        acquire = weighted_sum((avoid, 1.0), (to_target, 1.0), (swirl_target, 1.0), (noise, 0.2))
        deliver = weighted_sum((avoid, 1.0), (to_home, 1.0), (swirl_home, 1.0), (noise, 0.2))

        fsa = state_machine([
            (WANDER, visible, ACQUIRE),
            (ACQUIRE, holding_0, DELIVER),
            (ACQUIRE, not_visible, WANDER),
            (DELIVER, at_home, WANDER),
        ])
        by_state = {WANDER: wander, ACQUIRE: acquire, DELIVER: deliver}
        self.fsa = fsa
        self.steering = select(fsa, by_state)
        self.turret = select(fsa, by_state)
        self.fingers = dselect(fsa, {WANDER: OPEN, ACQUIRE: TRIGGER, DELIVER: CLOSED})

    def step(self) -> int:
        robot = self.robot
        ts = robot.get_time()
        res = self.steering.value(ts)
        robot.set_steer_heading(ts, res.t)
        robot.set_speed(ts, res.r)
        res = self.turret.value(ts)
        robot.set_turret_heading(ts, res.t)
        robot.set_gripper_fingers(ts, self.fingers.value(ts))
        robot.set_display_string(DISPLAY.get(self.fsa.value(ts), "blank"))
        return OK
