"""Java arithmetic rules that Python does not follow by default, for the ported teams.

The stock teams were written against Java doubles, which never raise: ``x / 0.0`` is ±∞ or NaN,
``Math.acos`` of an argument just outside [−1, 1] is NaN, ``(int)`` of NaN is 0, and
``Math.max``/``Math.min`` let NaN win and order −0.0 below +0.0 (stock-teams §0.1, §8.9, §9
item 11). These helpers give those results; they are used only where a stock team can meet such
an input, so the common path stays plain Python arithmetic.

Math functions are looked up in :mod:`tbsim.jmath` at call time, so the exact (fdlibm) mode chosen
by the kernel reaches this code.
"""

from __future__ import annotations

import math

from tbsim import jmath as jm

NAN = math.nan
INF = math.inf
PI = 3.141592653589793
PI2 = 2.0 * PI

_INT_MAX = 2**31 - 1
_INT_MIN = -(2**31)


def ieee_div(a: float, b: float) -> float:
    """``a / b`` with IEEE-754 results instead of ZeroDivisionError (0/0 = NaN, x/±0 = ±∞)."""
    try:
        return a / b
    except ZeroDivisionError:
        if a != a or a == 0.0:
            return NAN
        return math.copysign(INF, a) * math.copysign(1.0, b)


def acos(x: float) -> float:
    """Java's ``Math.acos``: NaN (not ValueError) outside [−1, 1]."""
    try:
        return jm.acos(x)
    except ValueError:
        return NAN


def cos(x: float) -> float:
    """Java's ``Math.cos``: NaN (not ValueError) for ±∞."""
    try:
        return jm.cos(x)
    except ValueError:
        return NAN


def java_int(x: float) -> int:
    """Java's ``(int)`` cast of a double: truncation, NaN → 0, saturating at the int limits."""
    if x != x:
        return 0
    if x >= _INT_MAX:
        return _INT_MAX
    if x <= _INT_MIN:
        return _INT_MIN
    return int(x)


def java_max(a: float, b: float) -> float:
    """Java's ``Math.max`` for doubles: NaN if either is NaN; +0.0 is larger than −0.0."""
    if a != a:
        return a
    if b != b:
        return b
    if a == 0.0 and b == 0.0:
        return b if math.copysign(1.0, a) < 0.0 else a
    return a if a >= b else b


def java_min(a: float, b: float) -> float:
    """Java's ``Math.min`` for doubles: NaN if either is NaN; −0.0 is smaller than +0.0."""
    if a != a:
        return a
    if b != b:
        return b
    if a == 0.0 and b == 0.0:
        return a if math.copysign(1.0, a) < 0.0 else b
    return a if a <= b else b


def rad_to_deg_int(a: float) -> int:
    """A heading in whole degrees for display strings: ``(int)((180.0 × a) / π)``."""
    pi = PI  # a C double when compiled
    return java_int((180.0 * a) / pi)
