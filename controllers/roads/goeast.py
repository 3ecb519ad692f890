"""``Domains/Roads/goeast``: drive east, swirling round obstacles (roads.dsc's vans).

Base speed 24 m/s (about 88 km/h), obstacles within 3 m, kin within 100 m. The steering is the
weighted sum of avoid-obstacles (sphere 9 m, gain 0), noise (gain 0), swirl round obstacles
towards the goal (sphere 9 m, gain 0.5) and move-to-goal (gain 0.7) towards the point (10 000, 0);
the speed is always full. The zero-gain schemas are still evaluated (their signed zeros enter the
sum), so they are built. The original also builds a unit-centre / formation graph it never
evaluates; tbsim leaves it out. Its console lines (``goeast .Configure()``, ``trialInit()``,
``trialEnd()``, ``quit()``) go to the ``tbsim.controllers.roads`` logger.

The noise schema's first timer and heading come from Java's unseeded ``Math.random()``; tbsim
draws them from ``context.java_random("Math.random", robot id)`` (they cannot change the course:
the noise gain is 0).
"""

from __future__ import annotations

import logging

from tbsim.controllers.clay import (
    v_Avoid_va,
    v_FixedPoint_,
    v_GlobalToEgo_rv,
    v_LinearAttraction_v,
    v_Noise_,
    v_Swirl_vav,
    va_Obstacles_r,
)
from tbsim.controllers.forage.common import weighted_sum
from tbsim.kernel.control import OK
from tbsim.roads.control import ControlSystemRescueVan
from tbsim.roads.van import RADIUS

log = logging.getLogger("tbsim.controllers.roads")

GOAL = (10000.0, 0.0)


class VanLifecycle(ControlSystemRescueVan):
    """The console lines the stock Roads control systems print in their lifecycle methods."""

    #: reads no dictionary / --set option (see tbsim.plugins.options)
    declared_options = ()

    def trial_start(self) -> None:
        log.info("trialInit()")

    def trial_end(self) -> None:
        log.info("trialEnd()")

    def quit(self) -> None:
        log.info("quit()")


class GoEast(VanLifecycle):
    """Head for (10 000, 0) at full speed."""

    def configure(self) -> None:
        log.info("goeast .Configure()")
        robot = self.robot
        robot.set_obstacle_max_range(3.0)
        robot.set_base_speed(24.0)
        robot.set_kin_max_range(100.0)
        obstacles = va_Obstacles_r(robot)
        goal = v_GlobalToEgo_rv(robot, v_FixedPoint_(*GOAL))
        avoid = v_Avoid_va(9.0, RADIUS + 0.1, obstacles)
        noise = v_Noise_(5, self.context.java_random("Math.random", robot.id), self.seed)
        swirl = v_Swirl_vav(9, RADIUS + 0.22, obstacles, goal)
        to_goal = v_LinearAttraction_v(0.4, 0.0, goal)
        self.steering = weighted_sum((avoid, 0.0), (noise, 0.0), (swirl, 0.5), (to_goal, 0.7))

    def step(self) -> int:
        robot = self.robot
        ts = robot.get_time()
        res = self.steering.value(ts)
        robot.set_steer_heading(ts, res.t)
        robot.set_speed(ts, 1.0)
        robot.set_display_string("Driving East")
        return OK
