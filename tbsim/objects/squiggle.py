"""``SquiggleBallSim``: an attractor that wanders (forage spec §2.6).

It moves at 0.61 m/s and picks a new random heading every 5 s, when its disc would cross the
bounds (per axis: that velocity component is zeroed first, so it keeps the shortened speed until
the next 5 s re-aim [quirk]), and when its **centre** would end inside an obstacle (closest-point
length ≤ 0; then it does not move). It pushes other attractors out to its radius. Once held or
deposited it never moves again.

The bounds are the drawing-bounds fields, ±10 m: TeamBots' GUI overwrote them with the visible
rectangle on every draw; tbsim keeps the headless value always.

**Deliberate difference:** TeamBots draws the headings from Java's unseeded process-wide
``Math.random()``, so every scene with a squiggle ball was irreproducible. tbsim draws them, in
the same places, from the run's stream for this ball (:func:`tbsim.randomness.math_random`, key
``("SquiggleBallSim", id, "heading")``): independent across seeds and balls (docs/randomness.md).
The first heading, drawn by Java's constructor, is drawn when the ball joins the world (the run's
streams live there); nothing reads the velocity in between.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from tbsim.geometry.units import PI2
from tbsim.geometry.vec2 import Vec2
from tbsim.objects.attractor import AttractorSim
from tbsim.randomness import math_random

if TYPE_CHECKING:
    from tbsim.kernel.world import World

SPEED = 0.61
REAIM_PERIOD_S = 5.0


class SquiggleBallSim(AttractorSim):
    has_dynamics = True
    java_name = "EDU.gatech.cc.is.simulation.SquiggleBallSim"

    def init(self, x, y, theta, radius, fg, bg, vision_class, id, seed):  # type: ignore[no-untyped-def]
        super().init(x, y, theta, radius, fg, bg, vision_class, id, seed)
        self.accumtime = 0.0
        self.velocity = Vec2(0.0, SPEED)
        self._obstacles: list = []
        self._pushables: list = []

    def _random_heading(self) -> float:
        """``Math.random() × 2π``, from the ball's stream of the run."""
        return self._random.next_double() * PI2

    def bind(self, world: "World") -> None:
        super().bind(world)
        self._random = math_random(world.context, "SquiggleBallSim", self.id, "heading")
        self.velocity.sett(self._random_heading())
        self._obstacles = [o for o in world.objects if o.is_obstacle and o is not self]
        # (pushable, whether its closest point is its centre: then |x − ppx| bounds it)
        self._pushables = [(o, bool(getattr(o, "closest_is_center", False)))
                           for o in world.objects if o.is_pushable and o is not self]

    def step(self, dt_ms: int, world: "World") -> None:
        if self.picked_up or self.deposited:
            return
        d = dt_ms / 1000.0
        self.accumtime = self.accumtime + d
        velocity = self.velocity
        if self.accumtime >= REAIM_PERIOD_S:
            self.accumtime = 0.0
            velocity.sett(self._random_heading())
            velocity.setr(SPEED)
        mvstep = Vec2(velocity.x, velocity.y)
        mvstep.setr(mvstep.r * d)
        r = self.radius
        ppx = self.x + mvstep.x
        ppy = self.y + mvstep.y
        if ppx + r > self.right or ppx - r < self.left:
            velocity.setx(0.0)
            mvstep.setx(0.0)
            velocity.sett(self._random_heading())
        if ppy + r > self.top or ppy - r < self.bottom:
            velocity.sety(0.0)
            mvstep.sety(0.0)
            velocity.sett(self._random_heading())
        ppx = self.x + mvstep.x
        ppy = self.y + mvstep.y
        moveok = True
        for o in self._obstacles:
            if o.closest_dist(ppx, ppy) <= 0:
                moveok = False
                velocity.sett(self._random_heading())
                break
        if moveok:
            self.x = self.x + mvstep.x
            self.y = self.y + mvstep.y
        for o, centred in self._pushables:
            if centred:
                dx = o.x - ppx
                if dx >= r or dx <= -r:
                    continue
                dy = o.y - ppy
                if dy >= r or dy <= -r:
                    continue
            if o.closest_dist(ppx, ppy) < r:
                tmp = o.closest_point(ppx, ppy)
                tmp.setr(r - tmp.r)
                o.push(tmp, velocity)
