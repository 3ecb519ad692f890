"""Clay's SoccerBots perceptual nodes: sensors as nodes, plus SchemaDemo's two helper features.

The pass-through nodes (ball, goals, teammates, opponents, can-kick) have no cache of their own:
each ``value(t)`` is one sensor call on the robot, so they return whatever the robot returns (fresh
vectors, except ``get_opponents``, which hands out the robot's cached list itself). In the compiled
build they are extension types whose robot is the compiled SocSmall robot, so a combinator's
evaluation of one is two C calls.

``v_SweetSpot_r``, ``b_BehindBall_r``, ``b_And_bb`` and ``b_Shorter_vv`` lived next to the teams
in TeamBots (stock-teams §6.2). Their caches start at 0 and refresh when ``t`` is later or −1, so
they too are stale at ``t = 0`` (and return their initial value: (1, 0), or false). The sweet spot
returns **its stored vector itself**, which ``v_LinearAttraction_v`` then rescales in place; that
aliasing is part of the behaviour.
"""

from __future__ import annotations

import math
from typing import Any

from tbsim import jmath as jm
from tbsim.geometry.vec2 import Vec2

from tbsim.controllers.clay.node import BooleanNode, VectorArrayNode, VectorNode

#: Half a robot radius (0.06 / 2): how far the ball must be ahead in x to count as "behind it".
_BEHIND_MARGIN = 0.06 / 2



class v_Ball_r(VectorNode):
    """Egocentric vector to the ball centre (one ``get_ball`` call per evaluation)."""

    __slots__ = ("robot",)

    def __init__(self, robot: Any) -> None:
        self.robot = robot

    def value(self, t: int) -> Vec2:
        return self.robot.get_ball(t)


class v_OurGoal_r(VectorNode):
    """Egocentric vector to the centre of the goal we defend."""

    __slots__ = ("robot",)

    def __init__(self, robot: Any) -> None:
        self.robot = robot

    def value(self, t: int) -> Vec2:
        return self.robot.get_our_goal(t)


class v_TheirGoal_r(VectorNode):
    """Egocentric vector to the centre of the goal we attack."""

    __slots__ = ("robot",)

    def __init__(self, robot: Any) -> None:
        self.robot = robot

    def value(self, t: int) -> Vec2:
        return self.robot.get_opponents_goal(t)


class va_Teammates_r(VectorArrayNode):
    """Surface-point vectors to the teammates (the robot's fresh copies)."""

    __slots__ = ("robot",)

    def __init__(self, robot: Any) -> None:
        self.robot = robot

    def value(self, t: int) -> list[Vec2]:
        return self.robot.get_teammates(t)


class va_Opponents_r(VectorArrayNode):
    """Surface-point vectors to the opponents (the robot's shared cached list)."""

    __slots__ = ("robot",)

    def __init__(self, robot: Any) -> None:
        self.robot = robot

    def value(self, t: int) -> list[Vec2]:
        return self.robot.get_opponents(t)


class b_CanKick_r(BooleanNode):
    """Whether the ball is in the kicker now (one ``can_kick`` call per evaluation)."""

    __slots__ = ("robot",)

    def __init__(self, robot: Any) -> None:
        self.robot = robot

    def value(self, t: int) -> bool:
        return self.robot.can_kick(t)


class v_SweetSpot_r(VectorNode):
    """The kick spot: one robot radius behind the ball on the line from their goal.

    Built as ``ball - goal``, length set to 0.06, plus ``ball``. Returns the stored object.
    """

    __slots__ = ("robot", "lasttime", "last")

    def __init__(self, robot: Any) -> None:
        self.robot = robot
        self.lasttime = 0
        self.last = Vec2()

    def value(self, t: int) -> Vec2:
        if t > self.lasttime or t == -1:
            if t != -1:
                self.lasttime = t
            robot = self.robot
            ball = robot.get_ball(t)
            goal = robot.get_opponents_goal(t)
            # spot := Vec2(ball); sub(goal); setr(0.06); add(ball), with Vec2's rules written out
            # (a zero vector keeps its heading, so Vec2(ball)'s atan2 is needed only then)
            atan2 = jm.atan2
            bx = ball.x
            by = ball.y
            x = bx - goal.x
            y = by - goal.y
            heading = atan2(y, x) if math.sqrt(x * x + y * y) > 0.0 else atan2(by, bx)
            x = 0.06 * jm.cos(heading) + bx
            y = 0.06 * jm.sin(heading) + by
            r = math.sqrt(x * x + y * y)
            if r > 0.0:
                heading = atan2(y, x)
            spot = Vec2.__new__(Vec2)
            spot.x = x
            spot.y = y
            spot.t = heading
            spot.r = r
            self.last = spot
        return self.last


class b_BehindBall_r(BooleanNode):
    """True when the ball is at least 3 cm further toward their goal than I am (x only).

    That is: ball and their goal lie on the same side of me in x, and |ball.x| ≥ 0.03.
    """

    __slots__ = ("robot", "lasttime", "val")

    def __init__(self, robot: Any) -> None:
        self.robot = robot
        self.lasttime = 0
        self.val = False

    def value(self, t: int) -> bool:
        if t > self.lasttime or t == -1:
            if t != -1:
                self.lasttime = t
            robot = self.robot
            ball = robot.get_ball(t)
            goal = robot.get_opponents_goal(t)
            bx = ball.x
            gx = goal.x
            self.val = ((bx < 0 and gx < 0) or (bx > 0 and gx > 0)) and abs(bx) >= _BEHIND_MARGIN
        return self.val


class b_And_bb(BooleanNode):
    """Both embedded booleans hold; both are evaluated every fresh time (no short circuit)."""

    __slots__ = ("a", "b", "lasttime", "val")

    def __init__(self, a: BooleanNode, b: BooleanNode) -> None:
        self.a = a
        self.b = b
        self.lasttime = 0
        self.val = False

    def value(self, t: int) -> bool:
        if t > self.lasttime or t == -1:
            if t != -1:
                self.lasttime = t
            first = self.a.value(t)
            second = self.b.value(t)
            self.val = first and second
        return self.val


class b_Shorter_vv(BooleanNode):
    """The first embedded vector is strictly shorter than the second (by |r|)."""

    __slots__ = ("a", "b", "lasttime", "val")

    def __init__(self, a: VectorNode, b: VectorNode) -> None:
        self.a = a
        self.b = b
        self.lasttime = 0
        self.val = False

    def value(self, t: int) -> bool:
        if t > self.lasttime or t == -1:
            if t > 0:
                self.lasttime = t
            first = self.a.value(t)
            second = self.b.value(t)
            self.val = abs(first.r) < abs(second.r)
        return self.val


__all__ = [
    "b_And_bb",
    "b_BehindBall_r",
    "b_Shorter_vv",
    "b_CanKick_r",
    "v_Ball_r",
    "v_OurGoal_r",
    "v_SweetSpot_r",
    "v_TheirGoal_r",
    "va_Opponents_r",
    "va_Teammates_r",
]
