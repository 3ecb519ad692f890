"""SibHeteroG: Mark Sibenac's BasicTeam variant with a cherry picker and a goal-hugging goalie.

Fixed roles by player number, full speed always:

* 0, the goalie, stays on its goal line at the ball's y (at y = 0 once it is more than 0.2 m off
  centre on the ball's side) while the ball is farther than 0.5 m, else goes for the kick spot,
  or for the ball itself once within 1.1 robot radii;
* 1, the *cherry picker*, waits 0.2 m on its own side of the centre spot while the ball or the
  centre is more than 5 radii away, else plays the ball like the goalie;
* 2 and 4 hold points 1.525/4 m north / south of the back spot (5 radii behind the ball);
* 3, the lead forward, always goes for the kick spot or the ball.

Players 1, 2 and 4 turn away from a teammate nearer than two radii. A robot kicks only when it
cannot be pushing toward its own goal: ahead of the quarter line on its own half's side, or it is
the goalie. No state between steps; deterministic (no randomness).
"""

from __future__ import annotations

from tbsim.geometry.vec2 import PI, Vec2
from tbsim.kernel.control import OK, ControlSystem

RADIUS = 0.06
#: Lateral offset of the wing points: a quarter of the field's width.
WING_OFFSET = 1.525 / 4
#: The quarter-field line: a player kicks only ahead of it (toward their goal).
QUARTER_LINE = 2.74 / 4


def _spot_behind_ball(ball: Vec2, theirgoal: Vec2, distance: float) -> Vec2:
    """The point ``distance`` behind the ball on the line from their goal."""
    spot = Vec2(ball.x, ball.y)
    spot.sub(theirgoal)
    spot.setr(distance)
    spot.add(ball)
    return spot


class SibHeteroG(ControlSystem):
    """TeamBots' SibHeteroG: BasicTeam's roles with a cherry picker and a careful kicker."""

    #: reads no dictionary / --set option (see tbsim.plugins.options)
    declared_options = ()

    robot_kind = "SocSmall"

    def step(self) -> int:
        robot = self.robot
        mypos = robot.get_position(-1).clone()
        ts = robot.get_time()
        ball = robot.get_ball(ts)
        ourgoal = robot.get_our_goal(ts)
        theirgoal = robot.get_opponents_goal(ts)
        mates = robot.get_teammates(ts)

        closest = Vec2(99999, 0)
        for m in mates:
            if m.r < closest.r:
                closest = m

        kickspot = _spot_behind_ball(ball, theirgoal, RADIUS)
        far_away = RADIUS * 5
        kick_dist = RADIUS * 1.1
        n = robot.get_player_number(ts)
        br = ball.r

        if n == 0:
            if br > 0.5:
                y = ball.y
                if ball.y > 0.0 and mypos.y > 0.2:
                    y = 0.0
                elif ball.y < 0.0 and mypos.y < -0.2:
                    y = 0.0
                result = Vec2(ourgoal.x, y)
            else:
                result = kickspot if br > kick_dist else ball
        elif n in (1, 2, 4):
            if n == 1 and (br > far_away or mypos.r > far_away):
                cherry = Vec2(-0.2, 0.0)
                if mypos.x + ourgoal.x > 0:
                    cherry.setx(0.2)
                cherry.sub(mypos)
                result = cherry
            elif n != 1 and br > far_away:
                backspot = _spot_behind_ball(ball, theirgoal, RADIUS * 5)
                offset = WING_OFFSET if n == 2 else -WING_OFFSET
                result = Vec2(backspot.x, backspot.y + offset)
            else:
                result = kickspot if br > kick_dist else ball
            if closest.r < RADIUS * 2:
                away = Vec2(closest.x, closest.y)
                away.sett(away.t + PI)
                result = away
        elif n == 3:
            result = kickspot if br > kick_dist else ball
        else:
            result = Vec2(0, 0)

        robot.set_steer_heading(ts, result.t)
        robot.set_speed(ts, 1.0)
        if robot.can_kick(ts):
            mx = mypos.x
            side = ourgoal.x + mx
            if (side < 0 and mx > -QUARTER_LINE) or (side > 0 and mx < QUARTER_LINE) or n == 0:
                robot.kick(ts)
        return OK
