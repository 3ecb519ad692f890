"""Clay's general-purpose motor-schema nodes: attraction, avoidance, swirl, sums, selection.

Each class is named as in Clay and follows stock-teams §6.2 to the bit: vectors are scaled through
``setr`` (never by multiplying x and y), the persistent ``last`` of Avoid/Swirl/WeightedSum is
zeroed with ``setr(0)`` so it keeps its previous heading and its signed zeros, and children are
evaluated in the order written. Children's returned vectors are mutated in place, as in the
original (they are fresh objects, except SweetSpot's stored vector, which LinearAttraction
rescales on purpose).

The summing nodes (Avoid, WeightedSum) write Vec2's ``setr``/``add`` out as float arithmetic:
the same operations in the same order, but the heading of the running sum is computed once, from
the last partial sum that was non-zero (``add`` recomputes it only when the length is > 0), and
not after every term.
"""

from __future__ import annotations

import logging
import math

from tbsim import jmath as jm
from tbsim.geometry.units import HUGE, PI, PI2, best_turn_rad
from tbsim.geometry.vec2 import Vec2
from tbsim.controllers.clay.node import (
    MAX_EMBEDDED,
    BooleanNode,
    IntNode,
    Node,
    VectorArrayNode,
    CachedVectorNode,
    VectorNode,
    empty_slots,
)

log = logging.getLogger("tbsim.controllers.clay")

_HALF_PI = PI / 2


def _flip(v: Vec2, t: float, r: float) -> None:
    """The end of Vec2.setr for a negative length r: heading turned by π, length |r|."""
    t += PI
    while t >= PI2:
        t -= PI2
    while t < 0:
        t += PI2
    v.t = t
    v.r = -r


class v_Average_vv(CachedVectorNode):
    """The midpoint of two vectors: ``a + b`` with its length halved (via setr, not x/2, y/2)."""

    __slots__ = ("a", "b")

    def __init__(self, a: VectorNode, b: VectorNode) -> None:
        super().__init__()
        self.a = a
        self.b = b

    def update(self, t: int) -> None:
        last = self.a.value(t)
        b = self.b.value(t)
        # last.add(b); last.setr(last.r × 0.5), written out (the length is never negative)
        x = last.x = last.x + b.x
        y = last.y = last.y + b.y
        r = math.sqrt(x * x + y * y)
        if r > 0:
            last.t = jm.atan2(y, x)
        heading = last.t
        r = last.r = r * 0.5
        last.y = r * jm.sin(heading)
        last.x = r * jm.cos(heading)
        self.last = last


class v_Avoid_va(CachedVectorNode):
    """Repulsion from a list of obstacles: full within ``safety``, linear out to ``sphere``.

    Each obstacle's magnitude is −HUGE inside the safety radius, −(sphere − r)/(sphere − safety)
    inside the sphere, else 0; the list elements are rescaled in place and summed. A sum longer
    than 1 is cut to the largest single magnitude.
    """

    __slots__ = ("sphere", "safety", "obstacles")

    def __init__(self, sphere: float, safety: float, obstacles: VectorArrayNode) -> None:
        super().__init__()
        if sphere < safety or sphere < 0 or safety < 0:
            log.warning("v_Avoid_va: illegal parameters")
            sphere, safety = 1.0, 0.0
        self.sphere = sphere
        self.safety = safety
        self.obstacles = obstacles

    def update(self, t: int) -> None:
        sin = jm.sin
        cos = jm.cos
        sphere = self.sphere
        safety = self.safety
        last = self.last
        heading = last.t
        # last.setr(0): a zero vector that keeps its heading (signed zeros)
        ly = 0.0 * sin(heading)
        lx = 0.0 * cos(heading)
        maxmag = 0.0
        nonzero = False
        nx = ny = 0.0
        for o in self.obstacles.value(t):
            r = o.r
            if r < safety:
                m = -1 * HUGE
            elif r < sphere:
                m = (-1 * (sphere - r)) / (sphere - safety)
            else:
                m = 0.0
            # o.setr(m), written out: the list element itself changes, as in the original.
            # m is never positive, so |m| is −m, and a negative m flips the element (Vec2.setr).
            ot = o.t
            if m < 0.0:
                o.r = -m
                oy = o.y = m * sin(ot)
                ox = o.x = m * cos(ot)
                ot += PI
                while ot >= PI2:
                    ot -= PI2
                while ot < 0.0:
                    ot += PI2
                o.t = ot
                if -m > maxmag:
                    maxmag = -m
            else:
                o.r = m
                oy = o.y = m * sin(ot)
                ox = o.x = m * cos(ot)
            lx = lx + ox
            ly = ly + oy
            if lx * lx + ly * ly > 0.0:
                nonzero = True
                nx = lx
                ny = ly
        if nonzero:
            heading = jm.atan2(ny, nx)
        lr = math.sqrt(lx * lx + ly * ly)
        if lr > 1.0:
            lr = maxmag
            ly = maxmag * sin(heading)
            lx = maxmag * cos(heading)
        last.x = lx
        last.y = ly
        last.t = heading
        last.r = lr


class v_LinearAttraction_v(CachedVectorNode):
    """Attraction toward a point: 0 inside ``dz``, ramping to 1 at ``cz``, 1 beyond.

    The child's vector is rescaled in place and becomes ``last``.
    """

    __slots__ = ("cz", "dz", "goal")

    def __init__(self, czr: float, dzr: float, goal: VectorNode) -> None:
        super().__init__()
        if czr < dzr or czr < 0 or dzr < 0:
            log.warning("v_LinearAttraction_v: illegal parameters")
            czr, dzr = 1.0, 0.0
        self.cz = czr
        self.dz = dzr
        self.goal = goal

    def update(self, t: int) -> None:
        g = self.goal.value(t)
        r = g.r
        dz = self.dz
        if r < dz:
            m = 0.0
        elif r < self.cz:
            m = (r - dz) / (self.cz - dz)
        else:
            m = 1.0
        # g.setr(m), written out: m is never negative (0 ≤ dz ≤ cz)
        heading = g.t
        g.r = m
        g.y = m * jm.sin(heading)
        g.x = m * jm.cos(heading)
        self.last = g


class v_Swirl_vv(CachedVectorNode):
    """Swirl round an obstacle, on the side where a reference heading lies.

    With ``td = −best_turn(ref, obstacle.t)``: if |td| < 90°, the result is the obstacle vector
    turned by +90° (td ≥ 0, reference counter-clockwise of the obstacle) or −90° (td < 0), with
    magnitude 1 inside ``safety``, falling linearly to 0 at ``sphere``; otherwise a zero vector.
    The obstacle node is evaluated before the reference node.
    """

    __slots__ = ("sphere", "safety", "obstacle", "reference")

    def __init__(
        self, sphere: float, safety: float, obstacle: VectorNode, reference: VectorNode
    ) -> None:
        super().__init__()
        if sphere < safety or sphere < 0 or safety < 0:
            log.warning("v_Swirl_vv: illegal parameters")
            sphere, safety = 1.0, 0.0
        self.sphere = sphere
        self.safety = safety
        self.obstacle = obstacle
        self.reference = reference

    def update(self, t: int) -> None:
        sin = jm.sin
        cos = jm.cos
        last = self.last
        # last.setr(0): a zero vector that keeps its heading (signed zeros)
        heading = last.t
        last.r = 0.0
        last.y = 0.0 * sin(heading)
        last.x = 0.0 * cos(heading)
        obs = self.obstacle.value(t)
        ref = self.reference.value(t).t
        td = -best_turn_rad(ref, obs.t)
        if abs(td) < _HALF_PI:
            # obs.sett(obs.t ± π/2) then obs.setr(m): only sett's heading survives the setr
            a = obs.t - _HALF_PI if td < 0 else obs.t + _HALF_PI
            while a > PI2:
                a -= PI2
            while a < 0:
                a += PI2
            obs.t = a
            r = obs.r
            if r < self.safety:
                m = 1.0
            elif r < self.sphere:
                m = (self.sphere - r) / (self.sphere - self.safety)
            else:
                m = 0.0
            # obs.setr(m) (m is never negative), then last.add(obs)
            obs.r = m
            oy = obs.y = m * sin(a)
            ox = obs.x = m * cos(a)
            x = last.x = last.x + ox
            y = last.y = last.y + oy
            r = last.r = math.sqrt(x * x + y * y)
            if r > 0:
                last.t = jm.atan2(y, x)


class v_StaticWeightedSum_va(CachedVectorNode):
    """The sum of the embedded vectors, each rescaled by its weight (through setr).

    ``embedded`` and ``weights`` have MAX_EMBEDDED slots; the sum stops at the first empty slot.
    """

    __slots__ = ("embedded", "weights")

    def __init__(self) -> None:
        super().__init__()
        self.embedded: list[Node | None] = empty_slots()
        self.weights: list[float] = [0.0] * MAX_EMBEDDED

    def add_term(self, node: VectorNode, weight: float) -> None:
        """Put ``node`` with ``weight`` into the first empty slot."""
        i = self.embedded.index(None)
        self.embedded[i] = node
        self.weights[i] = weight

    def update(self, t: int) -> None:
        sin = jm.sin
        cos = jm.cos
        last = self.last
        heading = last.t
        # last.setr(0): a zero vector that keeps its heading (signed zeros)
        ly = 0.0 * sin(heading)
        lx = 0.0 * cos(heading)
        nonzero = False
        nx = ny = 0.0
        embedded = self.embedded
        weights = self.weights
        for i in range(min(len(embedded), len(weights))):  # zip, as C when compiled
            node = embedded[i]
            if node is None:
                break
            weight = weights[i]
            tmp = node.value(t)
            # tmp.setr(tmp.r × weight), written out (a child may hand out a stored vector)
            k = tmp.r = tmp.r * weight
            tt = tmp.t
            ty = tmp.y = k * sin(tt)
            tx = tmp.x = k * cos(tt)
            if k < 0.0:
                _flip(tmp, tt, k)
            lx = lx + tx
            ly = ly + ty
            if lx * lx + ly * ly > 0.0:
                nonzero = True
                nx = lx
                ny = ly
        if nonzero:
            heading = jm.atan2(ny, nx)
        last.x = lx
        last.y = ly
        last.t = heading
        last.r = math.sqrt(lx * lx + ly * ly)


class v_Select_vai(CachedVectorNode):
    """The value of the embedded vector node chosen by an integer selector (e.g. a state)."""

    __slots__ = ("selector", "embedded")

    def __init__(self, selector: IntNode) -> None:
        super().__init__()
        self.selector = selector
        self.embedded: list[Node | None] = empty_slots()

    def update(self, t: int) -> None:
        choice = abs(self.selector.value(t))
        if choice < MAX_EMBEDDED:
            node = self.embedded[choice]
            if node is not None:
                self.last = node.value(t)
            else:
                log.warning("v_Select_vai: illegal selection: %d null.", choice)
        else:
            log.warning("v_Select_vai: illegal selection: %d out of range.", choice)


class i_Merge_ba(IntNode):
    """Booleans packed into an integer, the first slot most significant (a state number).

    Its cache differs from the vector nodes': it recomputes whenever ``t`` differs from the last
    time stamp, which starts at −1, so it *is* evaluated at ``t = 0``.
    """

    __slots__ = ("lasttime", "val", "embedded")

    def __init__(self) -> None:
        self.lasttime = -1
        self.val = 0
        self.embedded: list[BooleanNode | None] = empty_slots()  # type: ignore[assignment]

    def value(self, t: int) -> int:
        if t != self.lasttime:
            self.val = 0
            self.lasttime = t
            embedded = self.embedded
            b = embedded[0]
            if b is not None:
                self.val = b.int_value(t)
            i = 1
            while i < MAX_EMBEDDED:
                b = embedded[i]
                if b is None:
                    break
                self.val = self.val * 2 + b.int_value(t)
                i += 1
        return self.val


__all__ = [
    "i_Merge_ba",
    "v_Average_vv",
    "v_Avoid_va",
    "v_LinearAttraction_v",
    "v_Select_vai",
    "v_StaticWeightedSum_va",
    "v_Swirl_vv",
]
