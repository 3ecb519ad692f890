"""The SoccerBots ball and referee: ``GolfBallSim`` and ``GolfBallNoiseSim`` (spec §5.8–5.9).

The ball keeps the score and the kick-off state, and its step follows the original's order
exactly: tentative move, wall reflection (with the West-wall ``+R`` quirk), obstacle bounce on
the centre, move, linear deceleration *after* the move, goal test, 60 s shot clock, stuck rule.
The noisy ball deflects every push by ``U[0, 0.1)`` rad counter-clockwise, drawing from a
``java.util.Random`` seeded with the ball's loader seed (dsc seed + 5 in the stock file).

State is kept as floats with TeamBots ``Vec2`` semantics inlined: position ``x, y`` with its
polar angle ``_pt`` (needed because a reset sets the position's *length* to 0, which leaves signed
zeros given by that angle), velocity ``vx, vy, vt, vr``. Work whose result is already known bit
for bit (a ball at rest) is skipped.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

from tbsim import jmath as jm
from tbsim.geometry.units import PI, PI2, best_turn_rad
from tbsim.geometry.vec2 import Vec2
from tbsim.jrandom import JavaRandom
from tbsim.objects.base import CentreBody, SimulatedObject
from tbsim.soccer.field import FIELD_X, FIELD_Y, GOAL_HALF_WIDTH

if TYPE_CHECKING:
    from tbsim.kernel.world import World

BEGIN, PLAY, WEST_SCORE, EAST_SCORE = 0, 1, 2, 3
#: SocSmallSim's ball is the first object of this vision class
BALL_VISION_CLASS = 3

DECELERATION = 0.10  # m/s²
SHOT_CLOCK = 60.0  # s
STUCK_THRESHOLD = 0.01  # m
MAX_TRANSLATION = 0.50  # declared and unused by the original


class GolfBallCore(SimulatedObject):
    """The state, referee and dynamics of :class:`GolfBallSim` (an extension type in the compiled
    build, ball.pxd, hence apart from the class that adds the CentreBody mixin)."""

    def init(self, x, y, theta, radius, fg, bg, vision_class, id, seed):  # type: ignore[no-untyped-def]
        super().init(x, y, theta, radius, fg, bg, vision_class, id, seed)
        self._pt = jm.atan2(y, x)
        self._pt_dirty = False
        self._p_reset = False  # x, y are exactly 0·cos(_pt), 0·sin(_pt)
        self._v_synced = True  # vx, vy are exactly vr·cos(vt), vr·sin(vt)
        self.vx = 0.0
        self.vy = 0.0
        self.vt = 0.0
        self.vr = 0.0
        self.state = BEGIN
        self.west_score = 0
        self.east_score = 0
        self.shotclock = SHOT_CLOCK
        self.avg = 0.0
        self.rando = JavaRandom(seed)
        #: (kernel time ms, west, east) for every goal, in order.
        self.goals: list[tuple[int, int, int]] = []
        self.pushes = 0

    # -- referee (SocRef) ------------------------------------------------------------------
    def play_ball(self) -> bool:
        return self.state == PLAY

    def west_kick_off(self) -> bool:
        return self.state == BEGIN or self.state == EAST_SCORE

    def east_kick_off(self) -> bool:
        return self.state == WEST_SCORE

    def west_just_scored(self) -> bool:
        return self.state == WEST_SCORE

    def east_just_scored(self) -> bool:
        return self.state == EAST_SCORE

    # -- geometry --------------------------------------------------------------------------
    # closest point: the vector to the centre, radius ignored (CentreBody)

    # -- pushes and kicks ------------------------------------------------------------------
    def push(self, d: Vec2, v: Vec2) -> None:
        """Displace by ``d``, take ``v`` rebuilt from its components (plus noise if noisy)."""
        self._add_position(d.x, d.y)
        vx = v.x
        vy = v.y
        self.vx = vx
        self.vy = vy
        self.vt = jm.atan2(vy, vx)
        self.vr = math.sqrt(vx * vx + vy * vy)
        self._v_synced = False
        self.pushes += 1
        if self.noisy:
            self._set_velocity_angle(self.vt + self.rando.next_double() * 0.1)

    def _add_position(self, dx: float, dy: float) -> None:
        x = self.x = self.x + dx
        y = self.y = self.y + dy
        self._p_reset = False
        if math.sqrt(x * x + y * y) > 0.0:
            self._pt_dirty = True

    def _set_velocity_angle(self, t: float) -> None:  # Vec2.sett on the velocity
        while t > PI2:
            t -= PI2
        while t < 0.0:
            t += PI2
        self.vt = t
        r = self.vr
        self.vy = r * jm.sin(t)
        self.vx = r * jm.cos(t)
        self._v_synced = True

    def _reset_to_centre(self) -> None:
        """position.setr(0) and velocity.setr(0), as the goal, shot-clock and stuck rules do."""
        if not self._p_reset:
            if self._pt_dirty:
                self._pt = jm.atan2(self.y, self.x)
                self._pt_dirty = False
            pt = self._pt
            self.y = 0.0 * jm.sin(pt)
            self.x = 0.0 * jm.cos(pt)
            self._p_reset = True
        self._set_speed(0.0)
        self.shotclock = SHOT_CLOCK

    # -- dynamics --------------------------------------------------------------------------
    def step(self, dt_ms: int, world: "World") -> None:
        lx = self.x
        ly = self.y
        if self.state != PLAY:
            self.state = PLAY
        dt = dt_ms / 1000.0
        self.shotclock -= dt
        vx = self.vx
        vy = self.vy
        if vx == 0.0 and vy == 0.0:
            # Vec2(vx, vy).setr(0) gives back exactly these signed zeros: skip the trigonometry.
            mvx = vx
            mvy = vy
        else:
            mt = jm.atan2(vy, vx)
            mr = math.sqrt(vx * vx + vy * vy) * dt
            mvy = mr * jm.sin(mt)
            mvx = mr * jm.cos(mt)
        R = self.radius
        ppx = self.x + mvx
        ppy = self.y + mvy
        # Walls. x only outside the goal mouth; the West test uses +R (the original's bug).
        if abs(ppy) > GOAL_HALF_WIDTH:
            if ppx + R >= FIELD_X:
                self._set_vx(-abs(self.vx))
                mvx = -abs(mvx)
                ppx = self.x + mvx
            elif ppx + R <= -FIELD_X:
                self._set_vx(abs(self.vx))
                mvx = abs(mvx)
                ppx = self.x + mvx
        if ppy + R >= FIELD_Y:
            self._set_vy(-abs(self.vy))
            mvy = -abs(mvy)
        elif ppy - R <= -FIELD_Y:
            self._set_vy(abs(self.vy))
            mvy = abs(mvy)
        ppx = self.x + mvx
        ppy = self.y + mvy
        # Obstacles: the first one whose closest point from the centre has length <= 0.
        for o, circular in self._obstacles:
            if circular:  # inlined closest_dist: max(0, dist - r) <= 0
                dx = o.x - ppx
                dy = o.y - ppy
                if math.sqrt(dx * dx + dy * dy) > o.radius:
                    continue
            elif o.closest_dist(ppx, ppy) > 0.0:
                continue
            n = o.closest_point(ppx, ppy).t
            mvx = mvy = 0.0
            self._set_velocity_angle(PI + best_turn_rad(self.vt, n) + n)
            break
        self._add_position(mvx, mvy)
        # Decelerate after the move; the direction is kept.
        speed = self.vr - DECELERATION * dt
        if speed < 0.0:
            speed = 0.0
        self._set_speed(speed)
        # Goal test on the centre.
        x = self.x
        if abs(self.y) < GOAL_HALF_WIDTH and (x > FIELD_X or x < -FIELD_X):
            if x > FIELD_X:
                self.state = WEST_SCORE
                self.west_score += 1
            else:
                self.state = EAST_SCORE
                self.east_score += 1
            self._reset_to_centre()
            self.goals.append((world.sim_time, self.west_score, self.east_score))
        if self.shotclock <= 0.0:
            self._reset_to_centre()
        # Stuck rule (teleports above count as displacement).
        dx = lx - self.x
        dy = ly - self.y
        self.avg = 0.9 * self.avg + math.sqrt(dx * dx + dy * dy)
        if self.avg < STUCK_THRESHOLD:
            self._reset_to_centre()

    def _set_speed(self, speed: float) -> None:  # Vec2.setr on the velocity
        if speed == 0.0 and self.vr == 0.0 and self._v_synced:
            return  # the result would be the same bits
        self.vr = speed
        vt = self.vt
        self.vy = speed * jm.sin(vt)
        self.vx = speed * jm.cos(vt)
        self._v_synced = True

    def _set_vx(self, a: float) -> None:  # Vec2.setx on the velocity
        self._v_synced = False
        self.vx = a
        vy = self.vy
        r = self.vr = math.sqrt(a * a + vy * vy)
        if r > 0.0:
            self.vt = jm.atan2(vy, a)

    def _set_vy(self, a: float) -> None:  # Vec2.sety on the velocity
        self._v_synced = False
        self.vy = a
        vx = self.vx
        r = self.vr = math.sqrt(vx * vx + a * a)
        if r > 0.0:
            self.vt = jm.atan2(a, vx)

    def bind(self, world: "World") -> None:
        """Remember the obstacles to bounce off (every obstacle but the ball, file order)."""
        #: (obstacle, its ``circular`` flag read once), in file order
        self._obstacles = [(o, bool(getattr(o, "circular", False))) for o in world.objects
                           if o.is_obstacle and o is not self]

    # -- drawing ---------------------------------------------------------------------------
    def draw(self, canvas) -> None:  # type: ignore[no-untyped-def]
        """The ball in its first colour, and the score line in white above the field's top-left."""
        canvas.circle(self.x, self.y, self.radius, self.fg, None)
        canvas.text(-1.39, 0.7825 + 3 * canvas.scale, self.state_text(), 0xFFFFFF, 12.0)

    def state_text(self) -> str:
        return f"score: {self.west_score}:{self.east_score} shot: {int(self.shotclock)}"

    def report(self) -> dict:
        return {
            "west": self.west_score,
            "east": self.east_score,
            "goals": [list(g) for g in self.goals],
        }


class GolfBallSim(CentreBody, GolfBallCore):
    """The plain ball (used by ``commdemo.dsc``); also the referee (``SocRef``)."""

    #: reads no dictionary / --set option (see tbsim.plugins.options)
    declared_options = ()

    is_pushable = True
    is_pickupable = True
    has_dynamics = True
    java_name = "EDU.gatech.cc.is.simulation.GolfBallSim"
    noisy = False


class GolfBallNoiseSim(GolfBallSim):
    """The stock ball: every push is deflected by ``U[0, 0.1)`` rad counter-clockwise."""

    java_name = "EDU.gatech.cc.is.simulation.GolfBallNoiseSim"
    noisy = True
