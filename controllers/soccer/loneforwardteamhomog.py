"""LoneForwardTeamHomoG (Bryan Nagy): one attacker, four defenders, decided afresh every step.

Every robot runs the same rule. The robot nearest the ball (unless a teammate is more than 5 %
nearer) attacks: from the wrong side of the ball it "swirls" to a point two radii north or south
of the ball, otherwise it heads for the kick spot one radius behind the ball and, once there,
drives at the ball, kicking only when their goal is within 1 m. Everyone else defends: it steers
at a point near its own goal mouth, sidesteps a teammate closer than 0.08 m, and has an
"anti-trap" rule near the goal line. Full speed always.

Java quirks kept: the defending target *is* the ``ourgoal`` vector, mutated in place, so the later
tests read the mutated goal; the anti-trap rule calls ``setx`` twice (the second wins, with the
goal's y); the lone forward's kick needs both ``canKick`` and ``theirgoal.r <= 1``. The distances
``Math.pow(Math.pow(dx, 2.0) + Math.pow(dy, 2.0), .5)`` are ``sqrt(dx*dx + dy*dy)`` bit for bit
(fdlibm's pow returns ``x*x`` for y = 2 and ``sqrt(x)`` for y = 0.5, x >= +0).

Deterministic: no randomness; games are compared with Java's goal timelines.
"""

from __future__ import annotations

from math import sqrt

from tbsim.geometry.units import PI
from tbsim.geometry.vec2 import Vec2
from tbsim.kernel.control import OK, ControlSystem

RADIUS = 0.06


class LoneForwardTeamHomoG(ControlSystem):
    """TeamBots' LoneForwardTeamHomoG: the player nearest the ball attacks, the rest defend."""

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

        closest = Vec2(99999.0, 0.0)
        for m in mates:
            if m.r < closest.r:
                closest = m

        min_distance = 99999.0
        for m in mates:
            dx = ball.x - m.x
            dy = ball.y - m.y
            distance = sqrt(dx * dx + dy * dy)
            if distance < min_distance:
                min_distance = distance
        i_am_closest = not (ball.r * 0.95 > min_distance)

        kickspot = Vec2(ball.x, ball.y)
        kickspot.sub(theirgoal)
        kickspot.setr(RADIUS)
        kickspot.add(ball)

        frontspot = Vec2(ball.x, ball.y)
        frontspot.sub(theirgoal)
        frontspot.setr(-RADIUS * 2)
        frontspot.add(ball)

        goaliepos = Vec2(ourgoal.x + ball.x, ourgoal.y + ball.y)
        goaliepos.setr(goaliepos.r * 0.5)

        if i_am_closest:
            if kickspot.r > frontspot.r:
                if ball.y < 0:
                    result = Vec2(ball.x, ball.y + RADIUS * 2)
                    robot.set_display_string("Swirling North")
                else:
                    robot.set_display_string("Swirling South")
                    result = Vec2(ball.x, ball.y - RADIUS * 2)
            elif kickspot.r < RADIUS * 0.1:
                if robot.can_kick(ts) and theirgoal.r <= 1:
                    robot.kick(ts)
                result = ball
            else:
                robot.set_display_string("Seeking Kickspot")
                result = kickspot
        else:
            robot.set_display_string("Defending")
            result = ourgoal  # the same vector: what follows mutates ourgoal too
            result.sety((ourgoal.y + goaliepos.y * 0.5) / 2)
            result.setx(ourgoal.x + ball.x * 0.01)
            if abs(ourgoal.x) < 2 and closest.r < 0.08:
                away = Vec2(closest.x, closest.y)
                away.sett(away.t + PI)
                result.sety(away.y * 1.5)
                result.setx(0.0)
                robot.set_display_string("Defending and avoiding Teammate")
            if abs(ourgoal.x) < RADIUS * 5 and abs((ourgoal.y + goaliepos.y * 0.5) / 2) > RADIUS * 3:
                result.setx(ourgoal.x * -500)
                result.setx(ourgoal.y * 2)
                robot.set_display_string("Defending and avoiding Being Trapped")

        robot.set_steer_heading(ts, result.t)
        robot.set_speed(ts, 1.0)
        return OK
