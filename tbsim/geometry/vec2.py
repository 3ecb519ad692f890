"""TeamBots' ``Vec2``: a mutable 2-D vector holding Cartesian *and* polar forms.

The four public fields ``x, y, t, r`` follow the original's rules exactly (spec §6.1,
stock-teams §1), because ported teams and the physics depend on their bits:

* ``Vec2()`` is the unit vector (1, 0), not zero;
* ``r`` is ``sqrt(x*x + y*y)`` (never hypot); ``t`` is ``atan2(y, x)`` and is recomputed after
  ``setx``/``sety``/``add``/``sub`` **only if r > 0**, so a zero vector keeps its heading;
* ``sett`` normalises with loops to [0, 2π] and rebuilds x, y from r and t; ``setr`` rebuilds
  x, y from the *current* t (a negative length flips t but not x, y);
* ``normalize(r)`` is ``setr(r)``.

Angles come from :mod:`tbsim.jmath`, so the exact (fdlibm) mode reaches every team.
"""

from __future__ import annotations

import math

from tbsim import jmath as jm
from tbsim.geometry.units import REDUCE_FROM, reduce_loop

PI = 3.141592653589793
PI2 = 2.0 * PI


class Vec2:
    """A Java ``Vec2``. Construct with ``Vec2()``, ``Vec2(x, y)`` or copy with ``v.clone()``."""

    __slots__ = ("x", "y", "t", "r")

    PI = 3.141592653589793  # the module's PI and PI2, written out (a compiled class body
    PI2 = 2.0 * 3.141592653589793  # cannot read the module's typed constants)

    def __init__(self, x: float = 1.0, y: float = 0.0) -> None:
        self.x = x
        self.y = y
        self.t = jm.atan2(y, x)
        self.r = math.sqrt(x * x + y * y)

    @classmethod
    def raw(cls, x: float, y: float, t: float, r: float) -> "Vec2":
        """A vector with all four fields given as they are (the Java copy constructor's result)."""
        v = cls.__new__(cls)
        v.x = x
        v.y = y
        v.t = t
        v.r = r
        return v

    def clone(self) -> "Vec2":
        """A copy of all four fields, verbatim (an inconsistent t carries over)."""
        v = Vec2.__new__(Vec2)
        v.x = self.x
        v.y = self.y
        v.t = self.t
        v.r = self.r
        return v

    copy = clone

    def setx(self, x: float) -> None:
        self.x = x
        y = self.y
        r = self.r = math.sqrt(x * x + y * y)
        if r > 0.0:
            self.t = jm.atan2(y, x)

    def sety(self, y: float) -> None:
        self.y = y
        x = self.x
        r = self.r = math.sqrt(x * x + y * y)
        if r > 0.0:
            self.t = jm.atan2(y, x)

    def add(self, other: "Vec2") -> None:
        x = self.x = self.x + other.x
        y = self.y = self.y + other.y
        r = self.r = math.sqrt(x * x + y * y)
        if r > 0.0:
            self.t = jm.atan2(y, x)

    def sub(self, other: "Vec2") -> None:
        x = self.x = self.x - other.x
        y = self.y = self.y - other.y
        r = self.r = math.sqrt(x * x + y * y)
        if r > 0.0:
            self.t = jm.atan2(y, x)

    def sett(self, t: float) -> None:
        if not -REDUCE_FROM < t < REDUCE_FROM:  # bounded: see units.reduce_loop
            t = reduce_loop(t, PI2, REDUCE_FROM)
        while t > PI2:
            t -= PI2
        while t < 0.0:
            t += PI2
        self.t = t
        r = self.r
        self.y = r * jm.sin(t)
        self.x = r * jm.cos(t)

    def setr(self, r: float) -> None:
        self.r = r
        t = self.t
        self.y = r * jm.sin(t)
        self.x = r * jm.cos(t)
        if r < 0.0:
            t += PI
            while t >= PI2:
                t -= PI2
            while t < 0.0:
                t += PI2
            self.t = t
            self.r = -r

    normalize = setr

    def rotate(self, a: float) -> None:
        self.sett(self.t + a)

    def quadrant(self) -> int:
        q = self.t + PI / 4
        if q < 0.0:
            q += PI2
        return int(q / (PI / 2)) % 4

    def octant(self) -> int:
        q = self.t + PI / 8
        if q < 0.0:
            q += PI2
        return int(q / (PI / 4)) % 8

    def __repr__(self) -> str:
        return f"({_jd(self.x)},{_jd(self.y)}) ({_jd(self.r)},{_jd(self.t)})"

    __str__ = __repr__


def _jd(v: float) -> str:
    """Roughly Java's Double.toString (for display only)."""
    return repr(float(v))


def vector(x: float, y: float) -> Vec2:
    """``Vec2(x, y)``, the same four fields, built without a Python call when a compiled caller
    calls it (the robot's position, every evaluation of a cached Clay node)."""
    v = Vec2.__new__(Vec2)
    v.x = x
    v.y = y
    v.t = jm.atan2(y, x)
    v.r = math.sqrt(x * x + y * y)
    return v
