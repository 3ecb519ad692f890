"""CDTeamHetero: Cristian Dima's BasicTeam descendant with one job per player number.

The robot nearest the ball (no teammate more than a radius nearer) goes for the kick spot, at
full speed, or at half speed within 0.1 m, side-stepping to a point beside the kick spot when that
lies beyond the ball. The others, by number:

* 4, the striker: the centre spot (their side, 1.5 radii short) while the ball is in our half,
  else three radii south of the kick spot;
* 3, its support: 3.5 radii behind the ball in their half, six radii south of the centre point
  in ours;
* 2 and 1: on the line from a point 0.4 m behind our goal to the ball, 1.2 m and 0.8 m out;
* 0, the goalie: on that line 0.44 m out, or 0.68 m when an opponent is within two radii.

Supporting players stop within half a radius of their point. Everyone turns straight away from a
teammate within 0.1 m, and the field players from an opponent within 0.1 m; everyone kicks
whenever it can. Deterministic (no randomness).

Quirks kept: the "closest opponent" is the *last* opponent nearer than the closest teammate (the
original compares with the wrong variable), the side-step compares the robot's absolute y with
its egocentric goal vector, and the striker's point aliases (and moves) the kick spot.
"""

from __future__ import annotations

from math import sqrt

from tbsim.geometry.vec2 import PI, Vec2
from tbsim.kernel.control import OK, ControlSystem

ROBOT_RADIUS = 0.06
GOAL_WIDTH = 0.4
#: Within this distance of a robot, everyone turns away from it.
TOO_CLOSE = 0.10


def _behind_ball(ball: Vec2, theirgoal: Vec2, distance: float) -> Vec2:
    spot = Vec2(ball.x, ball.y)
    spot.sub(theirgoal)
    spot.setr(distance)
    spot.add(ball)
    return spot


def _centre(ourgoal: Vec2, theirgoal: Vec2) -> Vec2:
    """The point 1.5 radii short of the field's centre, seen from our goal."""
    centre = Vec2(theirgoal.x, theirgoal.y)
    centre.sub(ourgoal)
    centre.setr(centre.r / 2 - 1.5 * ROBOT_RADIUS)
    centre.add(ourgoal)
    return centre


def _on_goal_line(ball: Vec2, ourgoal: Vec2, direction: int, distance: float) -> Vec2:
    """The point ``distance`` from a spot one goal width behind our goal, toward the ball."""
    virtual = Vec2(ourgoal.x, ourgoal.y)
    virtual.setx(virtual.x - direction * GOAL_WIDTH)
    spot = ball.clone()
    spot.sub(virtual)
    spot.setr(distance)
    spot.add(virtual)
    return spot


def _away_from(v: Vec2) -> Vec2:
    away = Vec2(v.x, v.y)
    away.sett(away.t + PI)
    return away


def _stop_near(spot: Vec2) -> float:
    return 1.0 if spot.r > 0.5 * ROBOT_RADIUS else 0.0


class CDTeamHetero(ControlSystem):
    """TeamBots' CDTeamHetero: the closest player attacks, the others hold role points."""

    #: reads no dictionary / --set option (see tbsim.plugins.options)
    declared_options = ()

    robot_kind = "SocSmall"

    def step(self) -> int:
        robot = self.robot
        ts = robot.get_time()
        my_id = robot.get_player_number(ts)
        my_pos = robot.get_position(ts)
        ball = robot.get_ball(ts)
        ourgoal = robot.get_our_goal(ts)
        theirgoal = robot.get_opponents_goal(ts)
        direction = -1 if theirgoal.x < ourgoal.x else 1
        mates = robot.get_teammates(ts)
        opponents = robot.get_opponents(ts)

        in_our_half = (ball.x + my_pos.x) * direction < 0

        closest_mate = Vec2(99999, 0)
        for m in mates:
            if m.r < closest_mate.r:
                closest_mate = m
        closest_opp = Vec2(99999, 0)
        for o in opponents:
            if o.r < closest_mate.r:
                closest_opp = o

        closest_to_ball = True
        bx = ball.x
        by = ball.y
        for m in mates:
            dx = bx - m.x
            dy = by - m.y
            if sqrt(dx * dx + dy * dy) + ROBOT_RADIUS < ball.r:
                closest_to_ball = False

        kickspot = _behind_ball(ball, theirgoal, ROBOT_RADIUS)
        speed = 0.0
        result = Vec2(0, 0)
        if closest_to_ball:
            if ball.r > 0.1:
                speed = 1.0
                result = kickspot
            else:
                speed = 0.5
                if kickspot.r > ball.r:
                    side = (-1 if my_pos.y > ourgoal.y else 1) * 2
                    result = Vec2(0, 0)
                    result.sety(kickspot.y + side * ROBOT_RADIUS)
                else:
                    result = kickspot
        elif my_id == 4:
            if in_our_half:
                result = _centre(ourgoal, theirgoal)
                speed = _stop_near(result)
            else:
                result = kickspot
                result.sety(result.y - 3 * ROBOT_RADIUS)
                speed = 1.0
        elif my_id == 3:
            if not in_our_half:
                result = _behind_ball(ball, theirgoal, ROBOT_RADIUS * 3.5)
                speed = 1.0
            else:
                result = _centre(ourgoal, theirgoal)
                result.sety(result.y - 6 * ROBOT_RADIUS)
                speed = _stop_near(result)
        elif my_id in (1, 2):
            widths = 3 if my_id == 2 else 2
            result = _on_goal_line(ball, ourgoal, direction, widths * GOAL_WIDTH)
            speed = _stop_near(result)
        elif my_id == 0:
            coeff = 1.7 if closest_opp.r <= 2 * ROBOT_RADIUS else 1.1
            result = _on_goal_line(ball, ourgoal, direction, coeff * GOAL_WIDTH)
            speed = _stop_near(result)

        if closest_mate.r <= TOO_CLOSE:
            result = _away_from(closest_mate)
        if closest_opp.r <= TOO_CLOSE and my_id != 0:
            result = _away_from(closest_opp)

        robot.set_steer_heading(ts, result.t)
        robot.set_speed(ts, speed)
        if robot.can_kick(ts):
            robot.kick(ts)
        return OK
