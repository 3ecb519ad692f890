"""``Domains/Roads/gorescue`` and ``gorescue2``: drive a round of waypoints (kuwait.dsc's vans).

Base speed 40 m/s, obstacles within 3 m, kin within 100 m. A state machine steps through the
waypoints: in state i the van heads for waypoint i (weighted sum of avoid-obstacles, gain 0, and
move-to-goal, gain 0.7) and moves on to waypoint i + 1 when its centre is within 100 m of
waypoint i; after the last one it starts again. Speed is always full. The original also builds a
gripper selection it never uses; tbsim leaves it out. Lifecycle lines go to the
``tbsim.controllers.roads`` logger.

gorescue's round (Kuwait City): the US embassy, Third Ring Road, a hurt person at (−4000, 5000),
back along the ring road, the military hospital, and back. gorescue2's: the embassy, King
Abdulaziz street, the hotel at (3700, 4100), and back.
"""

from __future__ import annotations

from tbsim.controllers.clay import (
    b_Close_vv,
    v_Avoid_va,
    v_FixedPoint_,
    v_GlobalPosition_r,
    v_GlobalToEgo_rv,
    v_LinearAttraction_v,
    va_Obstacles_r,
)
from tbsim.controllers.forage.common import select, state_machine, weighted_sum
from tbsim.controllers.roads.goeast import VanLifecycle
from tbsim.kernel.control import OK
from tbsim.roads.van import RADIUS

#: within this many metres of a waypoint the van heads for the next one
ARRIVED = 100


class WaypointRound(VanLifecycle):
    """Drive to each of ``WAYPOINTS`` in turn, forever."""

    WAYPOINTS: tuple[tuple[float, float], ...] = ()

    def configure(self) -> None:
        robot = self.robot
        robot.set_obstacle_max_range(3.0)
        robot.set_base_speed(40.0)
        robot.set_kin_max_range(100.0)
        position = v_GlobalPosition_r(robot)
        obstacles = va_Obstacles_r(robot)
        points = [v_FixedPoint_(float(x), float(y)) for x, y in self.WAYPOINTS]
        avoid = v_Avoid_va(9.0, RADIUS + 0.1, obstacles)
        legs = {}
        edges = []
        n = len(points)
        for i, point in enumerate(points):
            to_point = v_LinearAttraction_v(0.4, 0.0, v_GlobalToEgo_rv(robot, point))
            legs[i] = weighted_sum((avoid, 0.0), (to_point, 0.7))
            edges.append((i, b_Close_vv(ARRIVED, position, point), (i + 1) % n))
        self.state = state_machine(edges)
        self.steering = select(self.state, legs)

    def step(self) -> int:
        robot = self.robot
        ts = robot.get_time()
        res = self.steering.value(ts)
        robot.set_steer_heading(ts, res.t)
        robot.set_speed(ts, 1.0)
        robot.set_display_string("GO_TO_GOAL")
        return OK


class GoRescue(WaypointRound):
    """The hurt person's round: embassy, ring road, person, ring road, hospital."""

    WAYPOINTS = ((0, 0), (-1100.0, -550), (-2600, 2650), (-4000, 5000), (-2600, 2650),
                 (-1100.0, -550), (-550, -1990), (-2050, -2990), (-550, -1990))


class GoRescue2(WaypointRound):
    """The hotel round: embassy, King Abdulaziz street, hotel, and back."""

    WAYPOINTS = ((0, 0), (1900, 1300), (3700, 4100), (1900, 1300), (0, 0))
