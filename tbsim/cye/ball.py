"""The CyeSoccer domain's balls: ``CyeBallSim`` and ``CyeBallNoiseSim`` (default-package classes).

``CyeBallSim`` is an attractor (pushable, pick-up-able, not an obstacle) that rolls:

* each step it moves by velocity·dt unless the moved disc touches an obstacle that is not a robot
  of vision class 0 — then it stays and bounces (heading π + best turn + the obstacle's heading);
  every such obstacle re-bounces it (no ``break``);
* it slows by 0.025 m/s²; a 60 s shot clock puts it back at the origin, at rest, but the clock
  restarts whenever the ball has barely moved (decayed mean step < 0.001 m);
* it is created at a random place in [−4, 4] × [−2, 2] (TeamBots: a clock-seeded ``Random``;
  tbsim: the run context's stream for the ball), at rest with a random heading (``Math.random()``).

A push from a robot: ``CyeBallSim`` uses the original's momentum formulas (their quirks included:
``b + sqrt(b² − 4ac)/2·a``, and the y component computed but not used); ``CyeBallNoiseSim``
moves by the push unless that touches a non-robot obstacle, takes the pusher's velocity and
turns it by up to ±0.05 rad drawn from ``Random(seed)`` (the .dsc seed, as in Java).
"""

from __future__ import annotations

import logging
from math import isnan, sqrt
from typing import TYPE_CHECKING, Any

from tbsim.geometry.units import PI, best_turn_rad
from tbsim.geometry.vec2 import Vec2
from tbsim.jrandom import JavaRandom
from tbsim.objects.base import SimulatedObject

if TYPE_CHECKING:
    from tbsim.kernel.world import World

log = logging.getLogger("tbsim.cye")

TIMEOUT = 60.0
DECELERATION = 0.025
MASS_BALL = 0.410
MASS_ROBOT = 13.0 * 0.45359
NOISE_MAG = 0.05
FAR = 99999999.0


def _dsign(a: float) -> float:
    if a < 0.0:
        return -1.0
    if a > 0.0:
        return 1.0
    return 0.0


def _jsqrt(x: float) -> float:
    return sqrt(x) if x >= 0.0 else float("nan")


class CyeBallSim(SimulatedObject):
    """A rolling soccer ball for Cye robots (``CyeBallSim``)."""

    #: reads no dictionary / --set option (see tbsim.plugins.options)
    declared_options = ()

    is_pushable = True
    is_pickupable = True
    has_dynamics = True
    java_name = "CyeBallSim"

    def __init__(self) -> None:
        super().__init__()
        self.pos = Vec2(0.0, 0.0)
        self.vel = Vec2(0.0, 0.0)
        self.shotclock = TIMEOUT
        self.avg_dist = 0.0
        self.time_passed = 0
        self.picked_up = False
        self.deposited = False
        self.pushes = 0
        self.ball_hits = 0
        self.resets = 0
        self.rando = JavaRandom(0)
        self._objects: list[Any] = []

    def init(self, x, y, theta, radius, fg, bg, vision_class, id, seed):  # type: ignore[no-untyped-def]
        super().init(x, y, theta, radius, fg, bg, vision_class, id, seed)
        self.pos = Vec2(x, y)
        self.rando = JavaRandom(seed)
        self.rando.next_double()

    def bind(self, world: "World") -> None:
        """Place the ball at random and give it its random heading (Java's unseeded draws,
        from the run context here)."""
        self._objects = list(world.objects)
        heading = world.context.java_random("CyeBallSim.heading", self.id).next_double()
        self.vel = Vec2(0.0, 0.0)
        self.vel.sett(heading * PI * 2)
        self.vel.setr(0.0)
        place = world.context.java_random("CyeBallSim.position", self.id)
        place.next_double()
        rx = 2.0 * (0.5 - place.next_double()) * 4.0
        ry = 2.0 * (0.5 - place.next_double()) * 2.0
        self.place(Vec2(rx, ry))
        log.info("position %r %r", self.x, self.y)

    def place(self, p: Vec2) -> None:
        """Put the ball at ``p`` (the position vector itself is kept, as Java's is)."""
        self.pos = p
        self.x = p.x
        self.y = p.y

    def _sync(self) -> None:
        self.x = self.pos.x
        self.y = self.pos.y

    # -- dynamics --------------------------------------------------------------------------
    def step(self, dt_ms: int, world: "World") -> None:
        self.time_passed += dt_ms
        pos = self.pos
        last = Vec2(pos.x, pos.y)
        d = dt_ms / 1000
        self.shotclock -= d
        vel = self.vel
        move = Vec2(vel.x, vel.y)
        move.setr(move.r * d)
        pp = Vec2(pos.x, pos.y)
        pp.add(move)
        px = pp.x
        py = pp.y
        r = self.radius
        me = self.id
        for o in self._objects:
            if o.is_obstacle and o.id != me:
                hit = o.check_collision_circle(px, py, r)
                if hit and o.vision_class != 0:
                    tmp = o.closest_point(px, py)
                    move = Vec2(0.0, 0.0)
                    bounce = best_turn_rad(vel.t, tmp.t)
                    vel.sett(PI + bounce + tmp.t)
        pos.add(move)
        for o in self._objects:
            if o.is_pushable and o.id != me:
                if o.check_collision_circle(px, py, r):
                    push_ball = getattr(o, "push_ball", None)
                    if push_ball is None:
                        raise TypeError(f"{self.java_name} pushed {type(o).__name__}, which is not "
                                        "a CyeBallSim (a ClassCastException in TeamBots)")
                    push_ball(o.closest_point(px, py), self.vel)
        vel = self.vel
        newvel = vel.r - (DECELERATION * d)
        if newvel < 0:
            newvel = 0.0
        vel.setr(newvel)
        if self.shotclock <= 0:
            self.shotclock = TIMEOUT
            self.resets += 1
            pos.setr(0.0)
            vel.setr(0.0)
        last.sub(pos)
        self.avg_dist = self.avg_dist * 0.9 + abs(last.r)
        if self.avg_dist < 0.001:
            self.shotclock = TIMEOUT
            vel.setr(0.0)
        self._sync()

    # -- object protocol -------------------------------------------------------------------
    def closest_point(self, fx: float, fy: float) -> Vec2:
        """Towards the centre, shortened by the radius (0 inside); far away while held."""
        if self.picked_up:
            return Vec2(FAR, 0.0)
        v = Vec2(self.pos.x, self.pos.y)
        v.sub(Vec2(fx, fy))
        if v.r < self.radius:
            v.setr(0.0)
        else:
            v.setr(v.r - self.radius)
        return v

    def closest_dist(self, fx: float, fy: float) -> float:
        return self.closest_point(fx, fy).r

    def get_center(self, fx: float, fy: float) -> Vec2:
        if self.picked_up:
            return Vec2(FAR, 0.0)
        v = Vec2(self.pos.x, self.pos.y)
        v.sub(Vec2(fx, fy))
        return v

    def check_collision_circle(self, cx: float, cy: float, radius: float) -> bool:
        return self.closest_point(cx, cy).r <= radius

    def check_collision_polygon(self, verts: list[list[float]]) -> bool:
        from tbsim.geometry.polygon2 import disc_hits_polygon

        return disc_hits_polygon(verts, self.pos.x, self.pos.y, self.radius)

    def push(self, d: Vec2, v: Vec2) -> None:
        """A robot's push: the original's momentum exchange (x only; y keeps the old velocity)."""
        self.pushes += 1
        ox = self.vel.x
        oy = self.vel.y
        # the original also computes the y component, then keeps the old one
        self.vel = Vec2(_robot_push(v.x, ox), oy)
        time = 0.001
        step = Vec2(time * self.vel.x, time * self.vel.y)
        probe = self.pos.clone()
        probe.add(step)
        for o in self._objects:
            if o.is_obstacle and o.id != self.id:
                if o.check_collision_circle(probe.x, probe.y, self.radius) and o.vision_class != 0:
                    step = Vec2(0.0, 0.0)
        self.pos.add(step)
        self._sync()

    def push_ball(self, d: Vec2, v: Vec2) -> None:
        """Another ball's push: unit masses, both components, a 0.5 ms move."""
        ox = self.vel.x
        oy = self.vel.y
        self.ball_hits += 1
        self.vel = Vec2(_ball_push(v.x, ox), _ball_push(v.y, oy))
        time = 0.0005
        self.pos.add(Vec2(time * self.vel.x, time * self.vel.y))
        self._sync()

    def pick_up(self, holder: object) -> None:
        self.picked_up = True
        log.info("picked up")

    def put_down(self, x: float, y: float) -> None:
        self.picked_up = False
        self.deposited = True
        self.vision_class = -1
        self.place(Vec2(x, y))
        log.info("put down")

    def report(self) -> dict[str, Any]:
        """Every Cye ball of the world: where it ended, pushes by robots and by balls, shot-clock
        resets."""
        balls = [o for o in self._objects if isinstance(o, CyeBallSim)] or [self]
        return {"cye_balls": [
            {"id": b.id, "x": b.x, "y": b.y, "pushes": b.pushes, "ball_hits": b.ball_hits,
             "shot_clock_resets": b.resets}
            for b in balls
        ]}

    def draw(self, canvas) -> None:  # type: ignore[no-untyped-def]
        canvas.circle(self.x, self.y, self.radius, self.fg, self.fg)


def _robot_push(vr: float, vb: float) -> float:
    """The new ball speed along one axis after a robot moving at ``vr`` hits the ball moving at
    ``vb``: the original's quadratic in the masses, with ``sqrt(...)/2*a`` as written."""
    cm = MASS_ROBOT * vr + MASS_BALL * vb
    k = 0.5 * MASS_ROBOT * vr * vr + 0.5 * MASS_BALL * vb * vb
    b = 2.0 * MASS_BALL * cm / MASS_ROBOT
    a = MASS_BALL * MASS_BALL / MASS_ROBOT + MASS_BALL
    c = cm * cm / MASS_ROBOT - 2 * k
    root = _jsqrt(b * b - 4 * a * c)
    plus = b + root / 2 * a
    minus = b - root / 2 * a
    robvel = (cm - MASS_BALL * plus) / MASS_ROBOT
    return _choose(vr, b * b < 4 * a * c, robvel, plus, minus)


def _ball_push(vo: float, vb: float) -> float:
    """The same for a ball moving at ``vo`` hitting this one (unit masses, other constants)."""
    cm = vo + vb
    k = 0.5 * vo * vo + 0.5 * vb * vb
    b = 2 * cm
    a = 2.0
    c = cm * cm - 2.0 * k
    root = _jsqrt(b * b - 4.0 * a * c)
    plus = b + root / 2 * a
    minus = b - root / 2 * a
    robvel = cm - plus
    return _choose(vo, b * b < 4 * a * c, robvel, plus, minus)


def _choose(v: float, complex_roots: bool, robvel: float, plus: float, minus: float) -> float:
    """The pusher's speed if the roots are complex or NaN, else the root whose implied pusher
    speed has the pusher's sign."""
    if complex_roots or isnan(robvel):
        return v
    if _dsign(robvel) == _dsign(v):
        return plus
    return minus


class CyeBallNoiseSim(CyeBallSim):
    """The noisy ball (``CyeBallNoiseSim``): pushes move it and give it the pusher's velocity,
    turned by a random angle of up to ±0.05 rad."""

    java_name = "CyeBallNoiseSim"

    def push(self, d: Vec2, v: Vec2) -> None:
        self.pushes += 1
        step = Vec2(d.x, d.y)
        probe = self.pos.clone()
        probe.add(step)
        for o in self._objects:
            if o.is_obstacle and o.id != self.id:
                if o.check_collision_circle(probe.x, probe.y, self.radius) and o.vision_class != 0:
                    step = Vec2(0.0, 0.0)
        self.pos.add(step)
        vel = Vec2(v.x, v.y)
        vel.sett(vel.t + (2.0 * (0.5 - self.rando.next_double()) * NOISE_MAG))
        self.vel = vel
        self._sync()
