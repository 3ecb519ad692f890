"""A motor-schema demo for the Walls domain (``Domains/Walls/walls.dsc`` names ``SchemaDemo``).

The TeamBots class that scene names is not described by tbsim's specifications, so this is
**tbsim's own** stand-in, not a port: a MultiForageN150 robot that heads for a goal point (the
scene's bin, at (10, 0) in ``walls.dsc`` and the Book exercises; override with the options
``goal_x`` / ``goal_y``), avoiding obstacles and swirling round them towards the goal, with a
little noise, and stops within 0.5 m of the goal. The turret looks where it steers. It is
registered as ``Walls.SchemaDemo``, so the soccer ``SchemaDemo`` keeps its bare name; the loader
picks this one for an N150 robot (a bare name is a default-package class of its domain).
"""

from __future__ import annotations

from tbsim.controllers.clay import (
    b_Close_vv,
    v_Avoid_va,
    v_FixedPoint_,
    v_GlobalPosition_r,
    v_GlobalToEgo_rv,
    v_LinearAttraction_v,
    v_Noise_,
    v_Swirl_vav,
    va_Obstacles_r,
)
from tbsim.controllers.forage.common import N150_RADIUS, weighted_sum
from tbsim.forage.control import ControlSystemMFN150
from tbsim.kernel.control import OK

DEFAULT_GOAL = (10.0, 0.0)
ARRIVED_RADIUS = 0.5


class WallsSchemaDemo(ControlSystemMFN150):
    """Go to the goal point between the walls; stop there."""

    def configure(self) -> None:
        robot = self.robot
        gx = float(self.options.get("goal_x", DEFAULT_GOAL[0]))
        gy = float(self.options.get("goal_y", DEFAULT_GOAL[1]))
        robot.set_obstacle_max_range(3.0)
        pos = v_GlobalPosition_r(robot)
        obstacles = va_Obstacles_r(robot)
        goal_g = v_FixedPoint_(gx, gy)
        goal = v_GlobalToEgo_rv(robot, goal_g)
        avoid = v_Avoid_va(1.5, N150_RADIUS + 0.1, obstacles)
        swirl = v_Swirl_vav(2.0, N150_RADIUS + 0.22, obstacles, goal)
        to_goal = v_LinearAttraction_v(1.0, 0.0, goal)
        noise = v_Noise_(5, self.math_random, self.seed)
        self.steering = weighted_sum((avoid, 1.0), (swirl, 1.0), (to_goal, 1.0), (noise, 0.1))
        self.arrived = b_Close_vv(ARRIVED_RADIUS, pos, goal_g)

    def step(self) -> int:
        robot = self.robot
        ts = robot.get_time()
        res = self.steering.value(ts)
        robot.set_steer_heading(ts, res.t)
        robot.set_turret_heading(ts, res.t)
        if self.arrived.value(ts):
            robot.set_speed(ts, 0.0)
            robot.set_display_string("at the goal")
        else:
            robot.set_speed(ts, res.r)
            robot.set_display_string("going to the goal")
        return OK
