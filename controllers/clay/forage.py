"""Clay nodes of the stock forage teams (forage spec §4): N150 sensors as nodes, list arithmetic,
memory (persist, watchdog, persist-blend), noise, swirl around many obstacles, and the state machine.

Caching classes (the observable part of Clay):

* **C0**, the common rule: fresh iff ``t > lasttime or t == -1``; on fresh ``lasttime := t`` only
  if ``t > 0``; initial ``lasttime`` 0, so **never fresh at t = 0** (the initial value is returned);
* **C−1**: the same with initial ``lasttime`` −1, so fresh at t = 0 (every t = 0 call);
* the FSA: fresh iff ``t != lasttime or t == -1`` (initial −1).

Vector lists are returned as fresh ``Vec2(x, y)`` copies unless stated; nodes mutate what their
children return in place, as in the original. Java's ``Math.random()`` (used by ``v_Noise_``'s
construction) is replaced by the control system's seeded ``math_random`` (deliberate difference).
"""

from __future__ import annotations

import logging
from math import sqrt
from typing import Any

from tbsim.geometry.units import PI, PI2, best_turn_rad
from tbsim.geometry.vec2 import Vec2
from tbsim.jrandom import JavaRandom
from tbsim.controllers.clay.node import (
    CachedVectorNode,
    IntNode,
    VectorArrayNode,
    VectorNode,
)

log = logging.getLogger("tbsim.controllers.clay")

_HALF_PI = PI / 2
#: slots of va_PersistBlend_va's memory
PERSIST_SLOTS = 50
_FAR = 99999999.0


def _copies(vs: list[Vec2]) -> list[Vec2]:
    return [Vec2(v.x, v.y) for v in vs]


# -- perceptual nodes -------------------------------------------------------------------------
class v_GlobalPosition_r(CachedVectorNode):
    """The robot's absolute position (C0, initially (1, 0))."""

    __slots__ = ("robot",)

    def __init__(self, robot: Any) -> None:
        super().__init__()
        self.robot = robot

    def update(self, t: int) -> None:
        self.last = self.robot.get_position(t)


class v_FixedPoint_(VectorNode):
    """A constant point, as a new vector on every call (no cache)."""

    __slots__ = ("px", "py")

    def __init__(self, x: float, y: float) -> None:
        self.px = x
        self.py = y

    def value(self, t: int) -> Vec2:
        return Vec2(self.px, self.py)


class v_GlobalToEgo_rv(CachedVectorNode):
    """A global point made egocentric: ``node − position`` (C0)."""

    __slots__ = ("robot", "node")

    def __init__(self, robot: Any, node: VectorNode) -> None:
        super().__init__()
        self.robot = robot
        self.node = node

    def update(self, t: int) -> None:
        last = self.node.value(t)
        last.sub(self.robot.get_position(t))
        self.last = last


class va_Obstacles_r(VectorArrayNode):
    """Pass-through: the robot's ``get_obstacles`` (its own cache, fresh copies)."""

    __slots__ = ("robot",)

    def __init__(self, robot: Any) -> None:
        self.robot = robot

    def value(self, t: int) -> list[Vec2]:
        return self.robot.get_obstacles(t)


class va_VisualObjects_r(VectorArrayNode):
    """Pass-through: the robot's ``get_visual_objects`` on one channel (vision class)."""

    __slots__ = ("channel", "robot")

    def __init__(self, channel: int, robot: Any) -> None:
        self.channel = channel
        self.robot = robot

    def value(self, t: int) -> list[Vec2]:
        return self.robot.get_visual_objects(t, self.channel)


class i_InGripper_r(IntNode):
    """The vision class of what is in the gripper, or −1 (C0, initially −1)."""

    __slots__ = ("robot", "lasttime", "val")

    def __init__(self, robot: Any) -> None:
        self.robot = robot
        self.lasttime = 0
        self.val = -1

    def value(self, t: int) -> int:
        if t > self.lasttime or t == -1:
            if t > 0:
                self.lasttime = t
            self.val = self.robot.get_object_in_gripper(t)
        return self.val


# -- vector lists ---------------------------------------------------------------------------
class _CachedList(VectorArrayNode):
    """A list node with a C0 (``lasttime`` 0) or C−1 (``lasttime`` −1) cache; returns copies."""

    __slots__ = ("lasttime", "last")

    def __init__(self, lasttime: int = 0) -> None:
        self.lasttime = lasttime
        self.last: list[Vec2] = []

    def value(self, t: int) -> list[Vec2]:
        if t > self.lasttime or t == -1:
            if t > 0:
                self.lasttime = t
            self.update(t)
        return _copies(self.last)

    def update(self, t: int) -> None:
        raise NotImplementedError


class va_Add_vav(_CachedList):
    """Every element of a list plus a vector (C−1): egocentric → global with the position."""

    __slots__ = ("items", "offset")

    def __init__(self, items: VectorArrayNode, offset: VectorNode) -> None:
        super().__init__(-1)
        self.items = items
        self.offset = offset

    def update(self, t: int) -> None:
        last = self.items.value(t)
        tmp = self.offset.value(t)
        for e in last:
            e.add(tmp)
        self.last = last


class va_Subtract_vav(_CachedList):
    """Every element of a list minus a vector (C−1): global → egocentric."""

    __slots__ = ("items", "offset")

    def __init__(self, items: VectorArrayNode, offset: VectorNode) -> None:
        super().__init__(-1)
        self.items = items
        self.offset = offset

    def update(self, t: int) -> None:
        last = self.items.value(t)
        tmp = self.offset.value(t)
        for e in last:
            e.sub(tmp)
        self.last = last


class va_FilterOutClose_vva(_CachedList):
    """The elements farther than ``r`` (strictly) from a point, in order (C0)."""

    __slots__ = ("r", "point", "items")

    def __init__(self, r: float, point: VectorNode, items: VectorArrayNode) -> None:
        super().__init__(0)
        self.r = r
        self.point = point
        self.items = items

    def update(self, t: int) -> None:
        p = self.point.value(t)
        px = p.x
        py = p.y
        r = self.r
        kept = []
        for e in self.items.value(t):
            dx = e.x - px
            dy = e.y - py
            if sqrt(dx * dx + dy * dy) > r:
                kept.append(e)
        self.last = kept


class va_Merge_vava(_CachedList):
    """Two lists one after the other (C0)."""

    __slots__ = ("a", "b")

    def __init__(self, a: VectorArrayNode, b: VectorArrayNode) -> None:
        super().__init__(0)
        self.a = a
        self.b = b

    def update(self, t: int) -> None:
        first = self.a.value(t)
        self.last = first + self.b.value(t)


class va_PersistBlend_va(_CachedList):
    """A short-term memory of points: matches (closer than ``mr``) are blended, others remembered.

    50 slots, each with an expiry time; a new point takes a match (first live slot within ``mr``,
    blended ``a·old + (1 − a)·new``), else the **last** expired slot, else the one expiring first.
    Every touched slot lives ``p_s`` seconds more; the value is the live slots in slot order (C0).
    """

    __slots__ = ("timeout", "mr", "a", "items", "mem", "exp")

    def __init__(self, p_s: float, mr: float, a: float, items: VectorArrayNode) -> None:
        super().__init__(0)
        self.timeout = int(p_s * 1000)
        self.mr = mr
        self.a = a
        self.items = items
        self.mem: list[Vec2 | None] = [None] * PERSIST_SLOTS
        self.exp: list[int] = [-1] * PERSIST_SLOTS

    def update(self, t: int) -> None:
        mem = self.mem
        exp = self.exp
        mr = self.mr
        a = self.a
        for e in self.items.value(t):
            ex = e.x
            ey = e.y
            match = False
            slot = -1
            oldstamp = _FAR
            oldest = 0
            for j in range(PERSIST_SLOTS):
                m = mem[j]
                xj = exp[j]
                if m is not None and t < xj:
                    dx = ex - m.x
                    dy = ey - m.y
                    if sqrt(dx * dx + dy * dy) < mr:
                        slot = j
                        match = True
                        break
                if t >= xj:
                    slot = j
                elif xj < oldstamp:
                    oldstamp = xj
                    oldest = j
            if slot == -1:
                slot = oldest
            if match:
                m = mem[slot]
                assert m is not None
                m.setx(a * m.x + (1 - a) * ex)
                m.sety(a * m.y + (1 - a) * ey)
            else:
                mem[slot] = e
            exp[slot] = t + self.timeout
        self.last = [m for m, xj in zip(mem, exp) if t < xj and m is not None]


class v_Closest_va(CachedVectorNode):
    """The shortest vector of a list (first on ties); a zero vector when the list is empty (C0)."""

    __slots__ = ("items",)

    def __init__(self, items: VectorArrayNode) -> None:
        super().__init__()
        self.items = items

    def update(self, t: int) -> None:
        last = self.last
        last.setr(0)  # mutates the previous choice (a copy): a stale heading, length 0
        best = _FAR
        for e in self.items.value(t):
            if e.r < best:
                best = e.r
                last = e
        self.last = last


# -- booleans and scalars -------------------------------------------------------------------
class v_Noise_(VectorNode):
    """A unit vector in a random direction, re-drawn after every ``timeout`` seconds.

    Construction draws the initial timer (× 5.0 whatever the timeout [quirk]) and heading from
    ``math_random`` (TeamBots: ``Math.random()``); later headings come from ``Random(seed)``.
    """

    __slots__ = ("timeout", "accum", "rng", "last", "lasttime")

    def __init__(self, timeout: float, math_random: JavaRandom, seed: int) -> None:
        self.accum = math_random.next_double() * 5.0
        self.rng = JavaRandom(0)
        self.last = Vec2()
        self.last.sett(math_random.next_double() * PI2)
        self.timeout = timeout
        self.rng.set_seed(seed)
        self.lasttime = 0

    def value(self, t: int) -> Vec2:
        if t > self.lasttime or t == -1:
            d = (t - self.lasttime) / 1000.0
            if t > 0:
                self.lasttime = t
            self.accum = self.accum + d
            if self.accum > self.timeout:
                self.accum = 0.0
                self.last.sett(self.rng.next_double() * PI2)
        last = self.last
        return Vec2(last.x, last.y)


class v_Swirl_vav(CachedVectorNode):
    """Swirl around every obstacle of a list towards a reference direction (C0).

    Each obstacle within ±90° of the reference is turned ±90° (towards the reference's side) and
    sized 1 inside ``safety``, falling linearly to 0 at ``sphere``; the sum's length is then set to
    the largest single magnitude (0 when none counts). The list is evaluated before the reference.
    """

    __slots__ = ("sphere", "safety", "items", "reference")

    def __init__(self, sphere: float, safety: float, items: VectorArrayNode,
                 reference: VectorNode) -> None:
        super().__init__()
        if sphere < safety or sphere < 0 or safety < 0:
            log.warning("v_Swirl_vav: illegal parameters")
            sphere, safety = 1.0, 0.0
        self.sphere = sphere
        self.safety = safety
        self.items = items
        self.reference = reference

    def update(self, t: int) -> None:
        maxmag = 0.0
        last = self.last
        last.setr(0)
        obs = self.items.value(t)
        ref = self.reference.value(t).t
        sphere = self.sphere
        safety = self.safety
        for o in obs:
            td = -best_turn_rad(ref, o.t)
            if abs(td) < _HALF_PI:
                if td < 0:
                    o.sett(o.t - _HALF_PI)
                else:
                    o.sett(o.t + _HALF_PI)
                r = o.r
                if r < safety:
                    m = 1.0
                elif r < sphere:
                    m = (sphere - r) / (sphere - safety)
                else:
                    m = 0.0
                o.setr(m)
                if abs(m) > maxmag:
                    maxmag = abs(m)
                last.add(o)
        last.setr(maxmag)


# -- state machine and selection ------------------------------------------------------------

# The logic nodes live in forage_logic.py; re-exported here so both spellings import.
from tbsim.controllers.clay.forage_logic import (  # noqa: E402
    b_Close_vv,
    b_Equal_i,
    b_NonNegative_s,
    b_NonZero_v,
    b_Not_s,
    b_Persist_s,
    b_WatchDog_s,
    d_Select_i,
    i_FSA_ba,
)

__all__ = [
    "b_Close_vv",
    "b_Equal_i",
    "b_NonNegative_s",
    "b_NonZero_v",
    "b_Not_s",
    "b_Persist_s",
    "b_WatchDog_s",
    "d_Select_i",
    "i_FSA_ba",
    "i_InGripper_r",
    "v_Closest_va",
    "v_FixedPoint_",
    "v_GlobalPosition_r",
    "v_GlobalToEgo_rv",
    "v_Noise_",
    "v_Swirl_vav",
    "va_Add_vav",
    "va_FilterOutClose_vva",
    "va_Merge_vava",
    "va_Obstacles_r",
    "va_PersistBlend_va",
    "va_Subtract_vav",
    "va_VisualObjects_r",
]
