"""Kechze: a hand-coded team with a dedicated goalie and a goalie-blocking forward (stock-teams §8).

Every robot first decides what it would do as a field player:

* **it has the ball** (within 10 cm and behind it): shoot if their goal is in line and near, clear
  the ball if it is the team's robot nearest our goal, else manoeuvre behind the ball;
* **otherwise**: the robot nearest the ball goes behind it; the one nearest the centre waits 10 cm
  from it on our side while the ball is far (> 1.3 m) from the centre; the others back away from a
  very close opponent or teammate, or run to where the ball will be in 0.6 s.

Player 0 then overrides that with a goalie routine that "eases" into a spot in front of our goal
(tracking the ball 0.2 s ahead), and player 4 with a run at their goal when a running average of
"an opponent is near their goal line" exceeds 0.7. A goalie that "has the ball" still kicks.

Quirks kept (each changes games): the nearest-opponent vector is reversed *in the robot's shared
opponent list* (a later goalie test reads it); behind-ball and clear-shot tests mix egocentric and
absolute vectors; the ball prediction divides by the integer time step with IEEE semantics (a NaN
at step 0 sends the goalie to its goal centre). Helpers that return a vector the step only reads
the heading and length of return those two numbers instead.
"""

from __future__ import annotations

from math import sqrt

from tbsim import jmath as jm
from tbsim.geometry.units import PI, PI2
from tbsim.geometry.vec2 import Vec2
from tbsim.kernel.control import OK, ControlSystem

from tbsim.controllers.soccer.jsemantics import NAN, ieee_div, java_max, java_min

GOAL_WIDTH = 0.4
BALL_RADIUS = 0.02
ROBOT_RADIUS = 0.06
CLOSE_TO_GOAL = 0.4
GOALIE_LOOK_AHEAD = 200
DEFAULT_LOOK_AHEAD = 600
CENTER_OFFSET = 0.1
CENTER_RADIUS = 1.3

_POST = GOAL_WIDTH / 2  # 0.2
#: "Close to the ball": not farther than (0.06 + 0.02) + 0.02 = 0.1.
_CLOSE_TO_BALL = (ROBOT_RADIUS + BALL_RADIUS) + BALL_RADIUS
_HALF_PI = PI / 2
_SIXTH_PI = PI / 6
_THREE_HALF_PI = PI * 1.5


def norm_pi(t: float) -> float:
    """Into [0, 2π] by repeated ±2π (strict upper test: 2π stays 2π)."""
    while t > PI2:
        t -= PI2
    while t < 0:
        t += PI2
    return t


def norm_zero(t: float) -> float:
    """Into [−π, π] by repeated ±2π."""
    while t > PI:
        t -= PI2
    while t < -PI:
        t += PI2
    return t


def quadrant(theta: float) -> int:
    """1–4 by the heading normalised to [0, 2π]; 0 and 2π count as quadrant 4."""
    t = norm_pi(theta)
    if t > 0 and t < PI * 0.5:
        return 1
    if t >= PI * 0.5 and t < PI:
        return 2
    if t >= PI and t < _THREE_HALF_PI:
        return 3
    return 4


def between(a: float, b: float, c: float) -> bool:
    """a lies in [min(b, c), max(b, c)], with Java's NaN-propagating max/min."""
    return a <= java_max(b, c) and a >= java_min(b, c)


class Kechze(ControlSystem):
    """TeamBots' Kechze. State between steps: the last ball and time, and the goalie average."""

    #: reads no dictionary / --set option (see tbsim.plugins.options)
    declared_options = ()

    robot_kind = "SocSmall"

    def configure(self) -> None:
        self.last_time = 0
        self.last_ball_x = 0.0  # last_ball := Vec2(0, 0); only its x and y are ever read
        self.last_ball_y = 0.0
        self.steps = 0
        self.ratio = 0.0

    # -- per-step predicates -------------------------------------------------------------------
    def _closest_to(self, rx: float, ry: float, ix: float, iy: float) -> bool:
        """My centre is at least as near to the item as every teammate's surface point."""
        dx = rx - ix
        dy = ry - iy
        mine = sqrt(dx * dx + dy * dy)
        for m in self.mates:
            dx = (m.x + rx) - ix
            dy = (m.y + ry) - iy
            if sqrt(dx * dx + dy * dy) < mine:
                return False
        return True

    def _behind_ball(self) -> bool:
        """The ball is between me and their goal in x, and its heading lies between the posts'."""
        bx = self.ball_x
        if self.east:
            if bx >= self.me.x:
                return False
        elif bx <= self.me.x:
            return False
        gx = self.theirgoal.x
        gy = self.theirgoal.y
        bt = self._ball_heading()
        top = jm.atan2(gy + _POST, gx)
        bottom = jm.atan2(gy - _POST, gx)
        return between(0, norm_zero(top - bt), norm_zero(bottom - bt))

    def _ball_heading(self) -> float:
        """Heading of the "absolute" ball Vec2(EgoBall) + me (kept if it is the zero vector)."""
        x = self.ball_x
        y = self.ball_y
        if sqrt(x * x + y * y) > 0:
            return jm.atan2(y, x)
        return jm.atan2(self.egoball.y, self.egoball.x)

    def _have_ball(self) -> bool:
        me = self.me
        dx = me.x - self.ball_x
        dy = me.y - self.ball_y
        return not (sqrt(dx * dx + dy * dy) > _CLOSE_TO_BALL) and self._behind_ball()

    def _clear_shot(self) -> bool:
        """The ball direction lies between the directions to their posts (as the original errs)."""
        me = self.me
        gx = self.theirgoal.x
        gy = self.theirgoal.y
        top = Vec2(gx, gy + _POST)
        top.sub(me)
        bottom = Vec2(gx, gy - _POST)
        bottom.sub(me)
        norm = norm_pi if self.east else norm_zero
        return between(norm(self.egoball.t), norm(top.t), norm(bottom.t))

    def _go_behind_ball(self) -> float:
        """Heading of a point behind the ball relative to their goal (one of four manoeuvres)."""
        e = self.egoball
        ks = Vec2(e.x, e.y)
        ks.sub(self.theirgoal)
        ks.sety(ks.y + ROBOT_RADIUS * 2)
        diff = e.t - self.theirgoal.t
        q = quadrant(diff)
        if q == 1 or q == 4:
            if abs(diff) < _SIXTH_PI:
                ks.setr(ROBOT_RADIUS)
                ks.add(e)
                return ks.t
            v = Vec2(ks.x, ks.y)
            v.setr(ROBOT_RADIUS * 1.5)
        else:
            v = Vec2(ks.x, ks.y)
            v.setr(ROBOT_RADIUS * 2)
            v.sett(v.t - _HALF_PI if q == 3 else v.t + _HALF_PI)
        v.add(e)
        return v.t

    def _ease(self, ts: int, sx: float, sy: float, heading: float) -> tuple[float, float]:
        """Heading and speed to ease onto the egocentric spot: slow when near or facing away."""
        run = Vec2(sx, sy)
        d = norm_pi(self.robot.get_steer_heading(ts) - run.t)
        if d > PI:
            d = norm_pi(PI2 - d)
        factor = (PI - d) / PI
        if factor < 0.0:
            factor = 0.0
        r = run.r
        speed = factor * r * 10 + 0.2
        if speed > 1.0:
            speed = 1.0
        if r < 0.01:
            return norm_pi(heading), 0.0
        return run.t, speed

    def _predict_ego(self, time: int, heading: bool) -> tuple[float, float, float]:
        """Egocentric ball position ``time`` ms ahead by linear extrapolation (centre if still).

        Returns (x, y, heading); the heading (NaN when not asked for) is only computed for
        callers that use it. The original's PREDICT / PREDICT_EGO with Vec2's rules written out:
        tmp := ball − last_ball; tmp.setr((tmp.r / dt) × (time − now)); a zero result becomes
        Vec2(0, 0), anything else (NaN included) gets the ball added; then me is subtracted.
        """
        atan2 = jm.atan2
        bx = self.ball_x
        by = self.ball_y
        x = bx - self.last_ball_x
        y = by - self.last_ball_y
        r = sqrt(x * x + y * y)
        t = atan2(y, x) if r > 0 else atan2(by, bx)
        k = ieee_div(r, self.curr_time - self.last_time) * (time - self.curr_time)
        y = k * jm.sin(t)
        x = k * jm.cos(t)
        if k < 0:  # Vec2.setr's flip (never met: speeds and look-aheads are positive)
            t = t + PI
            while t >= PI2:
                t -= PI2
            while t < 0:
                t += PI2
            k = -k
        if k == 0:
            x = y = t = 0.0
        else:
            x = x + bx
            y = y + by
            if heading and sqrt(x * x + y * y) > 0:
                t = atan2(y, x)
        me = self.me
        x = x - me.x
        y = y - me.y
        if heading:
            if sqrt(x * x + y * y) > 0:
                t = atan2(y, x)
            return x, y, t
        return x, y, NAN

    def _goalie(self, ts: int) -> tuple[float, float]:
        """Ease in front of our goal, toward the ball predicted 0.2 s ahead."""
        nx, ny, _ = self._predict_ego(GOALIE_LOOK_AHEAD + self.curr_time, False)
        ogx = self.ourgoal.x
        ogy = self.ourgoal.y
        bx = ogx - nx
        by = (ogy - ny) / 0.8
        east = self.east
        if sqrt(bx * bx + by * by) < CLOSE_TO_GOAL:
            x = nx + (1.0 if east else -1.0) * (ROBOT_RADIUS + BALL_RADIUS)
            y = ny
        else:
            x = ogx + (-0.9 if east else 0.9) * ROBOT_RADIUS
            y = (ogy + ny) / 2
            if y > (ogy + _POST) + ROBOT_RADIUS:
                y = (ogy + _POST) + ROBOT_RADIUS
            elif y < (ogy - _POST) - ROBOT_RADIUS:
                y = (ogy - _POST) - ROBOT_RADIUS
        if x != x or y != y:
            x = ogx
            y = ogy
        return self._ease(ts, x, y, PI if east else 0.0)

    def _have_goalie(self) -> bool:
        """An opponent (as now in the possibly mutated list) is within 18 cm of their goal line."""
        gx = self.theirgoal.x
        for o in self.opponents:
            if abs(o.x - gx) < 3 * ROBOT_RADIUS:
                return True
        return False

    def _block(self) -> float:
        """Heading of player 4's run: 18 cm below their lower post, or up the line when near it."""
        gx = self.theirgoal.x
        gy = self.theirgoal.y
        tmp = Vec2(gx, (gy - _POST) - 3 * ROBOT_RADIUS)
        if abs(gx) < ROBOT_RADIUS + BALL_RADIUS:
            tmp.sety(gy + _POST)
        return tmp.t

    # -- step ----------------------------------------------------------------------------------
    def step(self) -> int:
        robot = self.robot
        curr_time = robot.get_time()
        self.curr_time = curr_time
        me = self.me = robot.get_position(curr_time)
        kickball = False
        egoball = self.egoball = robot.get_ball(curr_time)
        # ball := Vec2(EgoBall) + me: the "absolute" ball the original works with (not the true one)
        bx = self.ball_x = egoball.x + me.x
        by = self.ball_y = egoball.y + me.y
        ourgoal = self.ourgoal = robot.get_our_goal(curr_time)
        self.theirgoal = robot.get_opponents_goal(curr_time)
        self.mates = robot.get_teammates(curr_time)
        opponents = self.opponents = robot.get_opponents(curr_time)
        east = self.east = ourgoal.x > 0
        speed = 1.0

        if self._have_ball():
            label = "Have Ball"
            if self._clear_shot() and self.theirgoal.r < 0.35:
                label = "Shooting"
                kickball = True
                heading = norm_pi(egoball.t)
            elif self._closest_to(me.x, me.y, ourgoal.x + me.x, ourgoal.y + me.y):
                label = "Clearing"
                kickball = True
                heading = norm_pi(egoball.t)
            else:
                heading = norm_pi(self._go_behind_ball())
        elif self._closest_to(me.x, me.y, bx, by):
            label = "Going to Ball"
            heading = norm_pi(self._go_behind_ball())
        elif self._closest_to(me.x, me.y, 0.0, 0.0) and sqrt(bx * bx + by * by) > CENTER_RADIUS:
            label = "Center"
            wait = Vec2(CENTER_OFFSET, 0.0) if ourgoal.x > 0 else Vec2(-CENTER_OFFSET, 0.0)
            wait.sub(me)
            heading, speed = self._ease(curr_time, wait.x, wait.y, PI if east else 0.0)
        else:
            nearest = None
            nearest_r = 99999.0
            for o in opponents:
                if o.r < nearest_r:
                    nearest = o
                    nearest_r = o.r
            if nearest_r < ROBOT_RADIUS * 2:
                label = "Avoiding Opp."
                # the shared cached opponent vector itself is turned round (read again below)
                nearest.sett(norm_pi(nearest.t + PI))
                nearest.setr(1.0)
                heading = nearest.t
            else:
                nearest = None
                nearest_r = 99999.0
                for m in self.mates:
                    if m.r < nearest_r:
                        nearest = m
                        nearest_r = m.r
                if nearest_r < ROBOT_RADIUS * 4:
                    label = "Avoiding Teammate"
                    heading = norm_pi(norm_pi(nearest.t + PI))
                else:
                    label = "Find Ball"
                    heading = self._predict_ego(curr_time + DEFAULT_LOOK_AHEAD, True)[2]

        player = robot.get_player_number(curr_time)
        if player == 0:
            label = "Goalie"
            heading, speed = self._goalie(curr_time)

        steps = self.steps + 1
        if steps > 100:
            steps = 100
        self.steps = steps
        self.ratio = self.ratio * (1.0 - 1.0 / steps) + (1.0 / steps) * (
            1.0 if self._have_goalie() else 0.0
        )
        if player == 4 and self.ratio > 0.7:
            label = "Block Goalie"
            heading = self._block()
            speed = 1.0

        robot.set_steer_heading(curr_time, heading)
        robot.set_speed(curr_time, speed)
        if robot.can_kick(curr_time) and kickball:
            robot.kick(curr_time)
        robot.set_display_string(label)
        self.last_time = curr_time
        self.last_ball_x = bx
        self.last_ball_y = by
        return OK
