"""DTeam (David H. Johnson): a reflexive, heuristic, heterogeneous team.

Roles by player number: 0 goalie (clears a ball behind it, else returns to or patrols the goal
mouth), 1 backup (drives the ball when it is the team's nearest, else waits three radii behind
it), 2 "offside" (parks just in front of the opponent nearest their goal), 3 designated driver
(always drives the ball), 4 centre (drives the ball when nearest, else waits at the mirror point
of its position through the centre). Driving means charging their goal when lined up behind the
ball, else moving to a point beside or behind it; a teammate or opponent closer than 1.4 radii
is avoided.

Java keeps the field side in a ``static int SIDE`` set by every robot's ``configure``: one value
for the whole JVM, so when DTeam plays both sides every DTeam robot uses the side of the *last*
DTeam robot configured (the East team in the stock layout). tbsim keeps it in the run's shared
state (``context.shared_state("DTeam")``), which gives the same sharing per run and never leaks
between runs. Quirks kept: ``ball.t < 4 radii`` compares an angle with a length; the goalie's
"goal area" patrol steers at (SIDE, ±7); vectors are built with the same ``sett``/``setr``/``sub``
sequences as the Java, since their bits decide the headings.

Deterministic: no randomness (the Java's random player is commented out); games are compared
with Java's goal timelines.
"""

from __future__ import annotations

from tbsim import jmath as jm
from tbsim.geometry.units import PI
from tbsim.geometry.vec2 import Vec2
from tbsim.kernel.control import OK, ControlSystem

RADIUS = 0.06
#: Teammates or opponents nearer than this are avoided.
AVOID = RADIUS * 1.4


def _closest_to(point: Vec2, objects: list[Vec2]) -> Vec2:
    """The object nearest ``point`` (the first on ties), or a new zero vector if there are none."""
    dist = 9999.0
    result = Vec2(0.0, 0.0)
    temp = Vec2(0.0, 0.0)
    for o in objects:
        temp.sett(o.t)
        temp.setr(o.r)
        temp.sub(point)
        if temp.r < dist:
            result = o
            dist = temp.r
    return result


class DTeam(ControlSystem):
    """TeamBots' DTeam: five fixed roles; the field side is a run-wide static."""

    #: reads no dictionary / --set option (see tbsim.plugins.options)
    declared_options = ()

    robot_kind = "SocSmall"

    def configure(self) -> None:
        robot = self.robot
        ts = robot.get_time()
        self._statics = self.context.shared_state("DTeam")
        self._statics["SIDE"] = -1 if robot.get_our_goal(ts).x < 0 else 1
        self.me = Vec2(0.0, 0.0)  # Java's static final ME: only its identity matters
        self.move = Vec2(0.0, 0.0)

    # -- per-step state ----------------------------------------------------------------------
    def _update_env(self) -> None:
        robot = self.robot
        ts = self.ts = robot.get_time()
        self.mynum = robot.get_player_number(ts)
        ball = self.ball = robot.get_ball(ts)
        self.ourgoal = robot.get_our_goal(ts)
        self.theirgoal = robot.get_opponents_goal(ts)
        mates = robot.get_teammates(ts)
        self.opponents = robot.get_opponents(ts)
        me = self.me
        self.closest_team = _closest_to(me, mates)
        self.closest_opp = _closest_to(me, self.opponents)
        closest = _closest_to(ball, mates)
        temp = Vec2(0.0, 0.0)
        temp.sett(closest.t)
        temp.setr(closest.r)
        temp.sub(ball)
        self.closest_to_ball = me if temp.r > ball.r else closest
        self.rotation = robot.get_steer_heading(ts)
        move = self.move
        move.sett(0.0)
        move.setr(0.0)
        self.kickit = False

    def step(self) -> int:
        self.side = self._statics["SIDE"]
        self._update_env()
        n = self.mynum
        if n == 0:
            self._play_goalie()
        elif n == 1:
            self._play_backup()
        elif n == 2:
            self._play_offside()
        elif n == 3:
            self._drive_ball()
        else:
            self._play_center()
        robot = self.robot
        ts = self.ts
        move = self.move
        robot.set_steer_heading(ts, move.t)
        robot.set_speed(ts, move.r)
        if self.kickit and robot.can_kick(ts):
            robot.kick(ts)
        return OK

    # -- roles ----------------------------------------------------------------------------------
    def _play_goalie(self) -> None:
        ball = self.ball
        ourgoal = self.ourgoal
        move = self.move
        if ball.x * self.side > 0:
            move.sett(ball.t)
            move.setr(1.0)
            self.kickit = True
        elif abs(ourgoal.x) > RADIUS * 1.4 or abs(ourgoal.y) > RADIUS * 4.25:
            move.sett(ourgoal.t)
            move.setr(1.0)
        else:
            move.sety(7.0 if ball.y > 0 else -7.0)
            move.setx(float(self.side))
            move.setr(0.0 if abs(ball.y) < RADIUS * 0.15 else 1.0)

    def _play_offside(self) -> None:
        goalie = _closest_to(self.theirgoal, self.opponents)
        spot = self.theirgoal  # mutated in place, as in the Java
        spot.sub(goalie)
        spot.setr(RADIUS)
        spot.add(goalie)
        move = self.move
        move.sett(spot.t)
        move.setr(1.0)
        if goalie is not self.closest_opp:
            self._avoid_collision()

    def _play_backup(self) -> None:
        if self.closest_to_ball is self.me:
            self._drive_ball()
            return
        ball = self.ball
        backup = Vec2(0.0, 0.0)
        backup.sett(ball.t)
        backup.setr(ball.r)
        backup.setx(backup.x + RADIUS * 3 * self.side)
        self._get_behind(backup, self.theirgoal)
        self._avoid_collision()

    def _play_center(self) -> None:
        center = self.robot.get_position(self.ts)
        center.setr(-center.r)
        if self.closest_to_ball is self.me:
            self._drive_ball()
        else:
            self._get_behind(center, self.theirgoal)
            self._avoid_collision()

    def _drive_ball(self) -> None:
        ball = self.ball
        theirgoal = self.theirgoal
        if abs(ball.t - theirgoal.t) < PI / 10 and ball.t < RADIUS * 4:
            move = self.move
            move.sett(theirgoal.t)
            move.setr(1.0)
            if abs(self.rotation - theirgoal.t) < PI / 8 and theirgoal.r < RADIUS * 15:
                self.kickit = True
        else:
            self._get_behind(ball, theirgoal)
            self._avoid_collision()

    # -- helpers --------------------------------------------------------------------------------
    def _get_behind(self, point: Vec2, orient: Vec2) -> None:
        """Steer (full speed) to a point 1.8 radii behind ``point`` seen from ``orient``, turned
        a quarter circle to the side when we are in front of it."""
        behind = Vec2(0.0, 0.0)
        behind.sett(orient.t)
        behind.setr(orient.r)
        behind.sub(point)
        behind.setr(-RADIUS * 1.8)
        a = abs(point.t - behind.t)
        if jm.cos(a) > 0:
            if jm.sin(a) > 0:
                behind.sett(behind.t + PI / 2)
            else:
                behind.sett(behind.t - PI / 2)
        move = self.move
        move.sett(point.t)
        move.setr(point.r)
        move.add(behind)
        move.setr(1.0)

    def _avoid_collision(self) -> None:
        """Head straight away from a teammate, else an opponent, nearer than 1.4 radii."""
        near = self.closest_team
        if not near.r < AVOID:
            near = self.closest_opp
            if not near.r < AVOID:
                return
        move = self.move
        move.setx(-near.x)
        move.sety(-near.y)
        move.setr(1.0)

