"""TeamBots' ``Units`` angle helpers (spec §6.2; stock-teams §1.4).

They are written as the original's loops, not with ``%``: the loops round at every pass, keep
``-0.0``, let NaN through, and ``clip_rad`` can return exactly 2π for a tiny negative input. Teams
and physics depend on those bits.
"""

from __future__ import annotations

PI = 3.141592653589793
PI2 = 2.0 * PI
#: The single-precision literal 99999999999999 widened to double.
HUGE = 100000000376832.0


def clip_rad(a: float) -> float:
    """Normalise to [0, 2π) by repeated ±2π (the result can be exactly 2π; NaN passes)."""
    while a >= PI2:
        a -= PI2
    while a < 0.0:
        a += PI2
    return a


def clip_deg(d: float) -> float:
    """Normalise degrees to [0, 360) by repeated ±360."""
    while d >= 360.0:
        d -= 360.0
    while d < 0.0:
        d += 360.0
    return d


def best_turn_rad(start: float, finish: float) -> float:
    """The signed smallest turn from ``start`` to ``finish``, in [−π, π]."""
    while start >= PI2:
        start -= PI2
    while start < 0.0:
        start += PI2
    while finish >= PI2:
        finish -= PI2
    while finish < 0.0:
        finish += PI2
    rot = finish - start
    if rot > PI:
        rot -= PI2
    elif rot < -PI:
        rot += PI2
    return rot


def best_turn_deg(start: float, finish: float) -> float:
    """The signed smallest turn in degrees, in [−180, 180]."""
    start = clip_deg(start)
    finish = clip_deg(finish)
    rot = finish - start
    if rot > 180.0:
        rot -= 360.0
    elif rot < -180.0:
        rot += 360.0
    return rot


def deg_to_rad(d: float) -> float:
    return PI2 * d / 360.0


def rad_to_deg(r: float) -> float:
    return r * 360.0 / PI2


def deg10_to_rad(d10: float) -> float:
    return PI2 * d10 / 3600.0


def rad_to_deg10(r: float) -> int:
    return int(r * 3600.0 / PI2)


def inch_to_meter(i: float) -> float:
    return i * 0.0254


def inch10_to_meter(i10: float) -> float:
    return i10 * 0.00254


def meter_to_inch(m: float) -> float:
    return m / 0.0254


def meter_to_inch10(m: float) -> int:
    return int(m / 0.00254)
