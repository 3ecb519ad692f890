"""BasicTeam: a hand-coded team with one positioning rule per player number (stock-teams §5).

Each step a robot works out a few places from its egocentric ball and goal vectors: the *kick
spot* (0.06 m behind the ball on the line from their goal), the *back spot* (0.3 m behind it),
points 0.7 m north and south of the back spot, and a *goalie point* halfway between the ball and
our goal centre. Player 0 (goalie), 1 (midback), 2 (north wing) and 4 (south wing) run to one of
those by their distance to the ball, and turn away from a teammate closer than 0.3 m; player 3
(lead forward) goes for the kick spot or the ball and never avoids. Full speed always; kick
whenever the ball is in the kicker.

Exactness notes: the spots are built exactly as the original builds them (sub, setr, add), since
their headings depend on sin/cos of the intermediate vector; the goalie point and "away" heading
are taken as the atan2 / sett results the original's vectors end up with. Only the spot a player
actually steers to is computed (the others are pure and unused); every sensor call still happens,
in the original's order. At step 0 the teammate list is empty, so nobody avoids.
"""

from __future__ import annotations

import math

from tbsim import jmath as jm
from tbsim.geometry.units import PI, PI2
from tbsim.geometry.vec2 import Vec2
from tbsim.kernel.control import OK, ControlSystem

#: Distance of the back spot behind the ball: 0.06 × 5, exactly the double 0.3.
BACK_DISTANCE = 0.06 * 5
#: How far the wing points lie north/south of the back spot.
WING_OFFSET = 0.7
#: A teammate's surface nearer than this makes players 0, 1, 2 and 4 turn away.
AVOID_DISTANCE = 0.3


def _spot_behind_ball(ball: Vec2, theirgoal: Vec2, distance: float) -> tuple[float, float, float]:
    """The point ``distance`` behind the ball on the line from their goal: (x, y, heading).

    The original's ``spot = Vec2(ball); spot.sub(theirgoal); spot.setr(distance); spot.add(ball)``
    with Vec2's rules written out (a zero vector keeps its heading), minus the unused atan2.
    """
    atan2 = jm.atan2
    bx = ball.x
    by = ball.y
    x = bx - theirgoal.x
    y = by - theirgoal.y
    t = atan2(y, x) if math.sqrt(x * x + y * y) > 0 else atan2(by, bx)
    y = distance * jm.sin(t) + by
    x = distance * jm.cos(t) + bx
    if math.sqrt(x * x + y * y) > 0:
        t = atan2(y, x)
    return x, y, t


class BasicTeam(ControlSystem):
    """TeamBots' BasicTeam: fixed roles by player number, no state between steps."""

    #: reads no dictionary / --set option (see tbsim.plugins.options)
    declared_options = ()

    robot_kind = "SocSmall"

    def step(self) -> int:
        robot = self.robot
        ts = robot.get_time()
        ball = robot.get_ball(ts)
        ourgoal = robot.get_our_goal(ts)
        theirgoal = robot.get_opponents_goal(ts)
        mates = robot.get_teammates(ts)

        heading = _heading(robot.get_player_number(ts), ball, ourgoal, theirgoal, mates)
        robot.set_steer_heading(ts, heading)
        robot.set_speed(ts, 1.0)
        if robot.can_kick(ts):
            robot.kick(ts)
        return OK


def _heading(n: int, ball: Vec2, ourgoal: Vec2, theirgoal: Vec2, mates: list[Vec2]) -> float:
    """BasicTeam's heading for player ``n`` (a function, so that the compiled build types it)."""
    closest = None
    closest_r = 99999.0
    for m in mates:
        if m.r < closest_r:
            closest = m
            closest_r = m.r

    br = ball.r
    if n == 3:
        heading = _spot_behind_ball(ball, theirgoal, 0.06)[2] if br > 0.3 else ball.t
    elif n in (0, 1, 2, 4):
        if closest_r < AVOID_DISTANCE:
            # away := Vec2(closest.x, closest.y); away.sett(away.t + π)
            heading = jm.atan2(closest.y, closest.x) + PI
            while heading > PI2:
                heading -= PI2
            while heading < 0:
                heading += PI2
        elif br > 0.5:
            if n == 0:
                # goaliepos := Vec2(ourgoal + ball); setr(r × 0.5) keeps its heading
                heading = jm.atan2(ourgoal.y + ball.y, ourgoal.x + ball.x)
            else:
                back_x, back_y, heading = _spot_behind_ball(ball, theirgoal, BACK_DISTANCE)
                if n == 2:
                    heading = jm.atan2(back_y + WING_OFFSET, back_x)
                elif n == 4:
                    heading = jm.atan2(back_y - WING_OFFSET, back_x)
        elif br > (0.1 if n == 0 else 0.3):
            heading = _spot_behind_ball(ball, theirgoal, 0.06)[2]
        else:
            heading = ball.t
    else:
        heading = 0.0  # no role matched (other team sizes): the original's Vec2(0, 0)
    return heading
