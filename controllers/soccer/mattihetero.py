"""MattiHetero (Matthias Felber): ball-chasers with a goalie, two wings and a back, built from BasicTeam.

Every robot that judges itself nearest the ball (overestimating its teammates' distances by 10 %,
so several may) goes for it: it steers to a spot just behind the ball, swinging round the ball
when it is on the wrong side, and at the ball itself when a shot along the ball's bearing is worth
taking. The others take a role by player number: 0 keeps goal (a point on the ball–goal line,
clamped to the goal mouth), 2 and 4 wait on the left and right of the ball, and anyone else
covers the back of the ball, stepping round a teammate nearer than four radii. A robot slows to
half speed near its target when facing away from it, and kicks only when ``shot_value`` of its
*current* heading is positive (teammates ahead and in range make it attractive, an opponent in
the line of fire forbids it); each kick is logged as Java prints it (``shot: <value>``).

Java quirks kept: ``shot_value`` scores the goal by the *ball's* bearing, not the shot's;
``theirgoal`` is moved one radius toward us before any use; the wings test ``ball − position``
(an egocentric minus an absolute vector); the goalie's "stay inside" branch sets x to zero before
adding the goal; divisions by a zero distance give Java's infinities (``jsemantics.ieee_div``);
``Math.asin`` is fdlibm's (``jmath.asin``).

Deterministic: no randomness; games are compared with Java's goal timelines.
"""

from __future__ import annotations

import logging

from tbsim import jmath as jm
from tbsim.controllers.soccer.jsemantics import ieee_div, java_min
from tbsim.dsc.javanum import java_double_text
from tbsim.geometry.units import PI, PI2
from tbsim.geometry.vec2 import Vec2
from tbsim.kernel.control import OK, ControlSystem

log = logging.getLogger(__name__)

RADIUS = 0.06
DEFENSE_RADIUS = 0.6
PASS_DISTANCE = 0.4
GOAL_WIDTH = 0.45
BALL_RADIUS = 0.02
#: How far the 30° "in front of a teammate" window reaches, as in ``1 - a / (π/6)``.
PASS_CONE = PI / 6


def normalize_zero(angle: float) -> float:
    """An angle in [−π, π], by Java's subtraction loops."""
    while angle > PI:
        angle -= PI2
    while angle < -PI:
        angle += PI2
    return angle


def toward(a: Vec2, b: Vec2) -> Vec2:
    """A new vector from ``a`` to ``b``: ``Vec2(b.x, b.y)`` minus ``a``."""
    temp = Vec2(b.x, b.y)
    temp.sub(a)
    return temp


def distance(a: Vec2 | None, b: Vec2 | None) -> float:
    """|a − b| (9999 when either is missing, as the Java's null test gives)."""
    if a is None or b is None:
        return 9999.0
    temp = a.clone()
    temp.sub(b)
    return temp.r


class MattiHetero(ControlSystem):
    """TeamBots' MattiHetero (see the module docstring)."""

    #: reads no dictionary / --set option (see tbsim.plugins.options)
    declared_options = ()

    robot_kind = "SocSmall"
    #: the display string the last _find_around_ball set (None: it set none)
    _around_label: str | None = None

    def configure(self) -> None:
        self.side = -1 if self.robot.get_our_goal(self.robot.get_time()).x < 0 else 1
        self.me = Vec2(0.0, 0.0)

    # -- the step -------------------------------------------------------------------------------
    def step(self) -> int:
        robot = self.robot
        side = self.side
        ts = robot.get_time()
        ball = self.ball = robot.get_ball(ts)
        center = robot.get_position(ts)
        self.ourgoal = ourgoal = robot.get_our_goal(ts)
        theirgoal = self.theirgoal = robot.get_opponents_goal(ts)
        theirgoal.setx(theirgoal.x + side * RADIUS)
        self.leftpost = Vec2(theirgoal.x, theirgoal.y - side * GOAL_WIDTH / 2.5)
        self.rightpost = Vec2(theirgoal.x, theirgoal.y + side * GOAL_WIDTH / 2.5)
        self.teammates = robot.get_teammates(ts)
        self.opponents = robot.get_opponents(ts)
        mynum = robot.get_player_number(ts)

        closest_mate = Vec2(99999.0, 0.0)
        for m in self.teammates:
            if m.r < closest_mate.r:
                closest_mate = m

        behind_ball = self._behind_ball()
        wing_r = java_min(distance(ball, theirgoal) / 4 + 0.15, 0.3)
        leftwing = behind_ball.clone()
        leftwing.rotate(-PI / 2)
        leftwing.setr(wing_r)
        rightwing = behind_ball.clone()
        rightwing.rotate(PI / 2)
        rightwing.setr(wing_r)
        if ball.x * side < 0:
            backwing = Vec2(side * 0.4, 0.0)
        else:
            backwing = behind_ball.clone()
            backwing.setr(0.25)

        result = self._find_around_ball(behind_ball)
        robot.set_display_string("to ball")
        if self._i_am_closest_to(ball):
            # Java computes the same spot again here (with or without the ball): same vector,
            # and the same display string it set the first time.
            if self._around_label is not None:
                robot.set_display_string(self._around_label)
            if self._shot_value(ball.t) > 0:
                result = ball
        elif mynum == 0:
            result = self._goalie_spot()
            robot.set_display_string("Goalie")
        elif mynum == 2 and -side * toward(center, ball).y < 0.55:
            behind_ball.add(leftwing)
            behind_ball.add(ball)
            result = behind_ball
            robot.set_display_string("leftwing")
        elif mynum == 4 and side * toward(center, ball).y < 0.55:
            behind_ball.add(rightwing)
            behind_ball.add(ball)
            result = behind_ball
            robot.set_display_string("rightwing")
        else:
            behind_ball.add(ball)
            behind_ball.add(backwing)
            robot.set_display_string("backwing")
            if closest_mate.r < 4 * RADIUS:
                result = self._find_around_player(closest_mate, behind_ball)

        if (
            result.r < 2 * RADIUS
            and abs(normalize_zero(robot.get_steer_heading(ts) - result.t)) > PI / 2
        ) or (result.r < BALL_RADIUS and ball.r > 2 * RADIUS):
            robot.set_speed(ts, 0.5)
        else:
            robot.set_speed(ts, 1.0)
        robot.set_steer_heading(ts, result.t)

        shot = self._shot_value(robot.get_steer_heading(ts))
        if robot.can_kick(ts) and shot > 0:
            robot.kick(ts)
            log.info("shot: %s", java_double_text(shot), extra={"sim_time_ms": ts})
        return OK

    # -- places ---------------------------------------------------------------------------------
    def _behind_ball(self) -> Vec2:
        """From the ball, the way to stand: away from their goal (1 radius) when the ball is far
        from ours, else toward our goal (1.5 radii)."""
        behind = toward(self.ball, self.ourgoal)
        if behind.r > DEFENSE_RADIUS:
            behind = toward(self.theirgoal, self.ball)
            behind.setr(RADIUS * 1.0)
        else:
            behind.setr(RADIUS * 1.5)
        return behind

    def _goalie_spot(self) -> Vec2:
        """Player 0's point on the ball–goal line: out by DEFENSE_RADIUS when the ball is deep in
        their half, part way out when it is far, else on our goal line within ±0.25 m."""
        ball = self.ball
        ourgoal = self.ourgoal
        temp = ball.clone()
        temp.sub(ourgoal)
        if temp.x * self.side < -2 * DEFENSE_RADIUS:
            temp.setr(DEFENSE_RADIUS)
            temp.add(ourgoal)
            temp.sety(ball.y)
        elif temp.r > DEFENSE_RADIUS:
            temp.setr(java_min(temp.r - DEFENSE_RADIUS, DEFENSE_RADIUS))
            temp.add(ourgoal)
        else:
            if temp.y > 0.25:
                temp.sety(0.25)
            if temp.y < -0.25:
                temp.sety(-0.25)
            temp.setx(0.0)
            temp.add(ourgoal)
        return temp

    def _find_around_ball(self, spot_from_ball: Vec2) -> Vec2:
        """The spot 0.3 radii from the ball toward ``spot_from_ball``, swung round the ball when
        we are on the wrong side of it (or nudged, to dribble, when we have it)."""
        ball = self.ball
        spot = spot_from_ball.clone()
        label = None
        spot.setr(RADIUS * 0.3)
        spot.add(ball)
        if abs(normalize_zero(spot_from_ball.t - toward(ball, self.me).t)) > PI / 2:
            swing = 1.2 * jm.asin(java_min(1.0, ieee_div(RADIUS, ball.r)))
            if normalize_zero(spot.t - ball.t) > 0:
                spot.rotate(swing)
                label = "Turn 'left"
            else:
                spot.rotate(-swing)
                label = "Turn 'right"
        elif spot.r < RADIUS and self._i_have_ball():
            if normalize_zero(spot.t - ball.t) > 0:
                spot.rotate(0.5)
            else:
                spot.rotate(-0.5)
            label = "Dribble"
        self._around_label = label
        if label is not None:
            self.robot.set_display_string(label)
        return spot

    def _find_around_player(self, player: Vec2, spot: Vec2) -> Vec2:
        """``spot``, swung round ``player`` when the player stands between us and it."""
        around = toward(player, spot)
        around.add(player)
        if abs(normalize_zero(toward(player, spot).t - toward(player, self.me).t)) > PI / 2:
            swing = 1.2 * jm.asin(java_min(1.0, ieee_div(1.9 * RADIUS, player.r)))
            if normalize_zero(around.t - player.t) > 0:
                around.rotate(swing)
                self.robot.set_display_string("avoid left")
            else:
                around.rotate(-swing)
                self.robot.set_display_string("avoid right")
        return around

    # -- judgements -----------------------------------------------------------------------------
    def _closest_teammate_to(self, spot: Vec2) -> Vec2 | None:
        closest = None
        closest_r = 9999.0
        for m in self.teammates:
            if distance(m, spot) < closest_r:
                closest = m
                closest_r = distance(closest, spot)
        return closest

    def _i_am_closest_to(self, spot: Vec2) -> bool:
        """No teammate is within 90 % of our distance to ``spot``, or to the point two radii
        behind the ball."""
        if distance(self._closest_teammate_to(spot), spot) > spot.r * 0.9:
            return True
        behind = self._behind_ball()
        behind.setr(2 * RADIUS)
        behind.add(self.ball)
        return distance(self._closest_teammate_to(behind), behind) > behind.r * 0.9

    def _i_have_ball(self) -> bool:
        """Nearest the ball, with the ball on the near side of their goal's bearing."""
        if not self._i_am_closest_to(self.ball):
            return False
        return abs(normalize_zero(self.theirgoal.t - self.ball.t)) < PI / 2

    def _shot_value(self, theta: float) -> float:
        """How good a kick along ``theta`` is: a pass lead for each teammate within 0.4 m, plus
        0.7 (3.5 when close) if the *ball* lies between their posts; −1 if an opponent is in the
        line of fire."""
        value = 0.0
        theirgoal = self.theirgoal
        for m in self.teammates:
            if m.r < PASS_DISTANCE:
                lead = normalize_zero(m.t - theta)
                if normalize_zero(theirgoal.t - m.t) < 0:
                    if lead > ieee_div(RADIUS, m.r):
                        lead = 1 - lead / PASS_CONE
                        if lead > 0:
                            value += lead
                elif lead < ieee_div(-RADIUS, m.r):
                    lead = 1 + lead / PASS_CONE
                    if lead > 0:
                        value += lead
        bearing = normalize_zero(self.ball.t - theirgoal.t)
        if bearing < normalize_zero(self.leftpost.t - theirgoal.t) and bearing > normalize_zero(
            self.rightpost.t - theirgoal.t
        ):
            value += 3.5 if theirgoal.r < PASS_DISTANCE else 0.7
        for o in self.opponents:
            if abs(jm.sin(normalize_zero(o.t - theta))) * o.r < RADIUS:
                value = -1.0
        return value
