"""``Domains/Walls/SchemaDemo``: go to the point (10, 0) with three motor schemas.

The robot sums, with fixed gains, avoid-obstacles (sphere 3 m, safety radius + 0.1 m, gain 0.8),
a noise vector (re-drawn every 10 s from ``Random(5)``, gain 0.2) and move-to-goal (full
strength beyond 0.4 m, gain 1.0) towards (10, 0), sees obstacles within 3 m and drives at
0.4 × its top speed. Body and turret steer to the sum's heading; the speed is the sum's length.
It never stops (there is no arrival test). Its ``configure`` prints three lines ("before 0.0",
"after  0.0", "after  1.0", a leftover Vec2 copy test); tbsim logs them on the
``tbsim.controllers.walls`` logger.

The noise schema's first timer and heading come from Java's unseeded ``Math.random()``; tbsim
draws them from ``context.java_random("Math.random", robot id)``. The Book domain's GainsDemo
(:mod:`tbsim.controllers.book.gains`) is this class with its gains taken from a window.
"""

from __future__ import annotations

import logging

from tbsim.controllers.clay import (
    VectorNode,
    v_Avoid_va,
    v_FixedPoint_,
    v_GlobalToEgo_rv,
    v_LinearAttraction_v,
    v_Noise_,
    va_Obstacles_r,
)
from tbsim.controllers.clay.winner import v_WinnerTakeAll_va
from tbsim.controllers.forage.common import N150_MAX_SPEED, N150_RADIUS, weighted_sum
from tbsim.forage.control import ControlSystemMFN150
from tbsim.jrandom import JavaRandom
from tbsim.kernel.control import OK

log = logging.getLogger("tbsim.controllers.walls")

HOMEBASE = (10.0, 0.0)
#: the gains TeamBots starts with (and SchemaDemo keeps)
MTG_GAIN = 1.0
NOISE_GAIN = 0.2
AVOID_GAIN = 0.8


class SchemaDemo(ControlSystemMFN150):
    """Avoid obstacles, wander a little and head for (10, 0)."""

    #: reads no dictionary / --set option (see tbsim.plugins.options)
    declared_options = ()

    mtggain = MTG_GAIN
    noisegain = NOISE_GAIN
    avoidgain = AVOID_GAIN
    #: True: weighted vector sum of the schemas; False: winner-take-all (GainsDemo2 only)
    vecsum = True

    @property
    def math_random(self) -> JavaRandom:
        """This robot's stand-in for Java's ``Math.random()``: one stream, drawn on by every
        (re)build of the graph, from ``context.java_random("Math.random", robot id)``."""
        if self._math_random is None:
            self._math_random = self.context.java_random("Math.random", self.robot.id)
        return self._math_random

    def configure(self) -> None:
        log.info("before 0.0")
        log.info("after  0.0")
        log.info("after  1.0")
        self.build()

    def build(self) -> None:
        """Set the robot's ranges and speed and (re)build the schema graph with the current gains."""
        robot = self.robot
        robot.set_obstacle_max_range(3.0)
        robot.set_base_speed(0.4 * N150_MAX_SPEED)
        obstacles = va_Obstacles_r(robot)
        home = v_GlobalToEgo_rv(robot, v_FixedPoint_(*HOMEBASE))
        avoid = v_Avoid_va(3.0, N150_RADIUS + 0.1, obstacles)
        to_home = v_LinearAttraction_v(0.4, 0.0, home)
        noise = v_Noise_(10, self.math_random, 5)
        terms = ((avoid, self.avoidgain), (noise, self.noisegain), (to_home, self.mtggain))
        go_home: VectorNode
        if self.vecsum:
            go_home = weighted_sum(*terms)
        else:
            wta = v_WinnerTakeAll_va()
            for node, weight in terms:
                wta.add_term(node, weight)
            go_home = wta
        self.steering = go_home
        self.turret = go_home

    def step(self) -> int:
        return self.drive(stop=False)

    def drive(self, stop: bool) -> int:
        """Steer body and turret along the schema sum; ``stop`` zeroes the speed (GainsDemo)."""
        robot = self.robot
        ts = robot.get_time()
        res = self.steering.value(ts)
        if stop:
            res.setr(0)
        robot.set_steer_heading(ts, res.t)
        robot.set_speed(ts, res.r)
        res = self.turret.value(ts)
        robot.set_turret_heading(ts, res.t)
        robot.set_display_string("trying to go to the goal")
        return OK
