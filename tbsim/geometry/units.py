"""TeamBots' ``Units`` angle helpers (spec §6.2; stock-teams §1.4).

They are written as the original's loops, not with ``%``: the loops round at every pass, keep
``-0.0``, let NaN through, and ``clip_rad`` can return exactly 2π for a tiny negative input. Teams
and physics depend on those bits.

The loops are bounded: an angle of magnitude ``REDUCE_FROM`` or more is first brought down by
:func:`reduce_loop`, which gives the bits the loop would give in a number of passes that grows
with the angle's exponent, not its size. Where the loop would never end (±inf, or once 2π is less
than half a unit in the last place, |a| >= 2**56 for radians) it raises :class:`AngleError`, a
ValueError, instead of hanging as TeamBots does.
"""

from __future__ import annotations

from math import frexp, ldexp

PI = 3.141592653589793
PI2 = 2.0 * PI
#: The single-precision literal 99999999999999 widened to double.
HUGE = 100000000376832.0
#: Angles at least this large (radians) are reduced by :func:`reduce_loop` before the loop.
REDUCE_FROM = 64.0
#: The same for degrees.
REDUCE_FROM_DEG = 4096.0


class AngleError(ValueError):
    """An angle whose TeamBots normalising loop would never end (infinite or too large)."""


def reduce_loop(a: float, period: float, bound: float) -> float:
    """What ``while a >= bound: a -= period`` (or, for a negative ``a``, ``while a <= -bound:
    a += period``) leaves, computed exactly but without one pass per period.

    Within one binade [2**e, 2**(e+1)) every double is a multiple of its ulp ``u``, and
    ``a - period`` rounds (ties to even) to ``a - s*u`` with one step ``s`` for the whole binade
    (a tie case settles on its step after one pass). So three real passes measure ``s``, and the
    passes that keep ``a`` at least two steps inside the binade are taken at once. ``bound`` must
    be at least 4 periods. NaN is returned as it is; :class:`AngleError` if the loop never ends.
    """
    if a != a:
        return a
    if a < 0.0:
        return -_reduce_positive(-a, period, bound, "+")
    return _reduce_positive(a, period, bound, "-")


def _reduce_positive(a: float, period: float, bound: float, sign: str) -> float:
    while a >= bound:
        a1 = a - period
        a2 = a1 - period
        a3 = a2 - period
        step = a2 - a3
        if not step > 0.0 or a1 == a:
            raise AngleError(
                f"angle {'-' if sign == '+' else ''}{a!r}: TeamBots' normalising loop"
                f" (repeated {sign}{period:g}) would never end"
            )
        mant, exp = frexp(a3)
        units = int(ldexp(mant, 53))  # a3 in ulps of its binade; the binade starts at 2**52 ulps
        s = int(ldexp(step, 53 - exp))
        n = (units - (1 << 52)) // s - 2
        a = a3 - ldexp(float(n * s), exp - 53) if n > 0 else a3
    return a


def clip_rad(a: float) -> float:
    """Normalise to [0, 2π) by repeated ±2π (the result can be exactly 2π; NaN passes)."""
    pi2 = PI2  # the constants as locals: C doubles when compiled
    bound = REDUCE_FROM
    if not -bound < a < bound:
        a = reduce_loop(a, pi2, bound)
    while a >= pi2:
        a -= pi2
    while a < 0.0:
        a += pi2
    return a


def clip_heading(a: float) -> float:
    """:func:`clip_rad` for a heading a control system asks for: NaN is refused (AngleError), as
    are the angles whose loop never ends, instead of steering a robot to nowhere."""
    if a != a:
        raise AngleError("heading NaN: a robot cannot steer to a heading that is not a number")
    return clip_rad(a)


def clip_deg(d: float) -> float:
    """Normalise degrees to [0, 360) by repeated ±360."""
    if not -REDUCE_FROM_DEG < d < REDUCE_FROM_DEG:
        d = reduce_loop(d, 360.0, REDUCE_FROM_DEG)
    while d >= 360.0:
        d -= 360.0
    while d < 0.0:
        d += 360.0
    return d


def best_turn_rad(start: float, finish: float) -> float:
    """The signed smallest turn from ``start`` to ``finish``, in [−π, π]."""
    pi = PI  # the constants as locals: C doubles when compiled
    pi2 = PI2
    bound = REDUCE_FROM
    if not -bound < start < bound:
        start = reduce_loop(start, pi2, bound)
    if not -bound < finish < bound:
        finish = reduce_loop(finish, pi2, bound)
    while start >= pi2:
        start -= pi2
    while start < 0.0:
        start += pi2
    while finish >= pi2:
        finish -= pi2
    while finish < 0.0:
        finish += pi2
    rot = finish - start
    if rot > pi:
        rot -= pi2
    elif rot < -pi:
        rot += pi2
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
