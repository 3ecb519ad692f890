"""Clay nodes of the CyeSoccer domain (default-package classes of ``Domains/CyeSoccer``) and the
steer-heading node its team reads.

* ``v_SteerHeading_r``: a unit vector along the robot's steer heading (C0 cache);
* ``b_ResetableBoolean_``: a boolean that others set; its value is what was set when the cache last
  refreshed (C0: not at t = 0);
* ``v_ResetableFixedPoint_``: a point others may move (a new vector on every call);
* ``v_SwirlToBall_v``: the CyeSoccer approach to the ball: swirl round it to its far side from
  the goal, then drive through it; it sets the tracking/kicking flags the team's FSA reads.
"""

from __future__ import annotations

import logging
from typing import Any

from tbsim import jmath as jm
from tbsim.controllers.clay.node import BooleanNode, CachedVectorNode, VectorNode
from tbsim.geometry.polygon2 import java_div
from tbsim.geometry.units import PI, deg_to_rad
from tbsim.geometry.vec2 import Vec2

log = logging.getLogger("tbsim.controllers.clay")

CAMERA_DISTANCE = 3.0
FIELD_OF_VIEW = 0.8 * deg_to_rad(100)
VERY_CLOSE_TO_BALL = 0.4
THETA_MAX = 3.0 * PI / 8.0
INNER_MAX_DISTANCE = 0.7
OUTER_MAX_DISTANCE = 1.0
CONE = PI / 6


class v_SteerHeading_r(CachedVectorNode):
    """A unit vector along the robot's steer heading (C0; initially (1, 0))."""

    __slots__ = ("robot",)

    def __init__(self, robot: Any) -> None:
        super().__init__()
        self.robot = robot

    def update(self, t: int) -> None:
        v = Vec2(1.0, 0.0)
        v.sett(self.robot.get_steer_heading(t))
        self.last = v


class b_ResetableBoolean_(BooleanNode):
    """A settable boolean, read through the C0 cache."""

    __slots__ = ("_value", "last_val", "lasttime")

    def __init__(self, initial: bool) -> None:
        self._value = initial
        self.last_val = False
        self.lasttime = 0

    def value(self, t: int) -> bool:
        if t > self.lasttime or t == -1:
            if t > 0:
                self.lasttime = t
            self.last_val = self._value
        return self.last_val

    def set_value(self, b: bool) -> None:
        self._value = b


class v_ResetableFixedPoint_(VectorNode):
    """A point that can be moved (``set_point``); each call returns a new vector."""

    __slots__ = ("point",)

    def __init__(self, x: float, y: float) -> None:
        log.info("in v_ResetableFixedPoint_.constructor(%r,%r)", x, y)
        self.point = Vec2(x, y)

    def set_point(self, x: float, y: float) -> None:
        log.info("in v_ResetableFixedPoint_.setPoint(%r,%r)", x, y)
        self.point = Vec2(x, y)

    def value(self, t: int) -> Vec2:
        return Vec2(self.point.x, self.point.y)


class v_SwirlToBall_v(VectorNode):
    """Towards the ball's far side from the goal (see the module docstring).

    Every call first clears "done kicking" and "waiting to kick" and sets "ball tracked"; only a
    call with a fresh time stamp (``t > lasttime``, C0) computes, else the zero vector is
    returned. An unseen ball that should be in view clears "ball tracked". Within
    0.27 + ``stop_distance`` of the ball, ball and goal both within ±30°, it sets "done kicking"
    (``stop_distance`` ≤ 0) or "waiting to kick".
    """

    __slots__ = ("pos", "closest", "home", "visible", "stop_distance", "tracked", "waiting",
                 "done", "heading", "global_ball", "in_angle_cone", "ball_close", "lasttime")

    def __init__(self, pos: VectorNode, closest: VectorNode, home: VectorNode, visible: BooleanNode,
                 stop_distance: float, tracked: b_ResetableBoolean_, waiting: b_ResetableBoolean_,
                 done: b_ResetableBoolean_, heading: VectorNode) -> None:
        self.pos = pos
        self.closest = closest
        self.home = home
        self.visible = visible
        self.global_ball = Vec2(0.0, 0.0)
        self.stop_distance = stop_distance
        self.tracked = tracked
        self.waiting = waiting
        self.done = done
        self.in_angle_cone = False
        self.ball_close = False
        self.heading = heading
        self.lasttime = 0

    def value(self, t: int) -> Vec2:
        result = Vec2(0.0, 0.0)
        self.done.set_value(False)
        self.waiting.set_value(False)
        self.tracked.set_value(True)
        if not (t > self.lasttime or t == -1):
            return result
        if t > 0:
            self.lasttime = t
        robot = self.pos.value(t)
        if self.visible.value(t):
            ball = self.closest.value(t)
            ball.setr(ball.r)
            g = robot.clone()
            g.add(ball)
            self.global_ball = g
        else:
            ball = self.global_ball.clone()
            ball.sub(robot)
            heading = self.heading.value(t)
            angle = heading.t - ball.t
            if ball.r <= CAMERA_DISTANCE and abs(angle) <= 0.5 * FIELD_OF_VIEW:
                self.tracked.set_value(False)
                self.ball_close = False
                self.in_angle_cone = False
                return result
        goal = self.home.value(t)
        to_goal = goal.clone()
        to_goal.sub(ball)
        if ball.r < 0.27 + self.stop_distance and _in_cone(ball, goal):
            if self.stop_distance <= 0:
                self.done.set_value(True)
            else:
                self.waiting.set_value(True)
            log.info("at ball, waiting for next state to move ball")
            self.ball_close = False
            self.in_angle_cone = False
            return result
        if goal.t == to_goal.t:
            theta = 0.0
        else:
            phi = java_div(goal.r * goal.r - to_goal.r * to_goal.r - ball.r * ball.r,
                           -2.0 * to_goal.r * ball.r)
            phi = jm.acos(phi)
            theta = abs(PI - phi)
        if theta <= THETA_MAX or (self.in_angle_cone and ball.r <= VERY_CLOSE_TO_BALL):
            self.in_angle_cone = True
        if ball.r < INNER_MAX_DISTANCE:
            self.ball_close = True
        elif ball.r > OUTER_MAX_DISTANCE:
            self.ball_close = False
        if ball.r != 0.0:
            dxb = ball.x / ball.r
            dyb = ball.y / ball.r
        else:
            dxb = dyb = 0.0
        gb = self.global_ball
        if to_goal.x >= 0.0:
            turn = -1.0 if _above_line(robot, to_goal, gb) else 1.0
        else:
            turn = 1.0 if _above_line(robot, to_goal, gb) else -1.0
        dxp = -1.0 * turn * dyb
        dyp = turn * dxb
        log.debug("robot to ball %r %r %r; perp %r %r", turn, dxb, dyb, dxp, dyp)
        if self.in_angle_cone:
            alpha = theta / THETA_MAX
            return Vec2(alpha * dxp + (1.0 - alpha) * dxb, alpha * dyp + (1.0 - alpha) * dyb)
        if self.ball_close:
            return Vec2(dxp, dyp)
        return Vec2(ball.x - java_div(0.75 * to_goal.x, to_goal.r),
                    ball.y - java_div(0.75 * to_goal.y, to_goal.r))


def _above_line(point: Vec2, line: Vec2, start: Vec2) -> bool:
    if line.x != 0:
        m = line.y / line.x
    else:
        return point.x <= start.x
    b = start.y - m * start.x
    return point.y >= (m * point.x + b)


def _in_cone(ball: Vec2, goal: Vec2) -> bool:
    return abs(ball.t) < CONE and abs(goal.t) < CONE
