"""Numbers the way TeamBots 2.0e reads them: StreamTokenizer's digits, Java's text, Java's casts.

TeamBots' reader never calls a decimal parser. StreamTokenizer accumulates the digits in a double
(``v = 10*v + d``) and divides once by a power of ten built by repeated multiplication; that is not
always correctly rounded for long digit strings, so this module does the same (spec §2.3). Pass 1
then rewrites every number with ``Double.toString`` and pass 2 reads that text again, which is
why :func:`stock_value` goes through :func:`java_double_text`; values of 10^7 and more, or below
10^-3, come out in scientific notation, which pass 2 cannot read (spec §2.4.3).
"""

from __future__ import annotations

import math
from functools import lru_cache
from typing import NamedTuple

_LONG_MIN, _LONG_MAX = -(1 << 63), (1 << 63) - 1
_INT_MIN, _INT_MAX = -(1 << 31), (1 << 31) - 1


def _powers_of_ten(count: int) -> list[float]:
    """10^0 .. 10^(count-1) built as StreamTokenizer builds them, by repeated multiplication."""
    table = [1.0]
    denom = 1.0
    for _ in range(count - 1):
        denom *= 10.0
        table.append(denom)
    return table


_POW10 = _powers_of_ten(400)  # from 10^309 on every entry is inf, as in Java


def accumulate(text: str) -> float:
    """The value StreamTokenizer gives a number token's text (``-?digits[.digits]``)."""
    negative = text.startswith("-")
    body = text[1:] if negative else text
    whole, _, fraction = body.partition(".")
    digits = whole + fraction
    if len(digits) <= 15:  # below 2^53 every partial sum is exact, so int() gives the same double
        value = float(int(digits)) if digits else 0.0
    else:
        value = 0.0
        for ch in digits:
            value = value * 10.0 + (ord(ch) - 48)
    places = len(fraction)
    if places:
        denom = _POW10[places] if places < len(_POW10) else math.inf
        value = value / denom
    return -value if negative else value


def java_double_text(value: float) -> str:
    """``Double.toString(value)``: plain between 10^-3 and 10^7, else ``d.dddEn`` (spec §2.4.3)."""
    if math.isnan(value):
        return "NaN"
    if math.isinf(value):
        return "Infinity" if value > 0 else "-Infinity"
    if value == 0.0:
        return "-0.0" if math.copysign(1.0, value) < 0 else "0.0"
    magnitude = abs(value)
    if 1e-3 <= magnitude < 1e7:
        return repr(value)  # Python's repr is plain, shortest and has a '.digit' in this range
    sign = "-" if value < 0 else ""
    from decimal import Decimal  # only for magnitudes outside 10^-3..10^7: not paid at start-up

    _, digit_tuple, exponent = Decimal(repr(magnitude)).as_tuple()
    digits = "".join(map(str, digit_tuple))
    point_exponent = len(digits) + int(exponent) - 1
    digits = digits.rstrip("0") or "0"
    return f"{sign}{digits[0]}.{digits[1:] or '0'}E{point_exponent}"


class NumberReading(NamedTuple):
    """What one number token means: tbsim's value, and TeamBots' reading if that differs."""

    value: float
    #: None when TeamBots reads the number as written. Otherwise the text pass 1 writes
    #: (``1.26785987E8``), which pass 2 reads as ``stock_number`` followed by ``stray_word``.
    java_text: str | None = None
    stock_number: float | None = None
    stray_word: str | None = None


@lru_cache(maxsize=8192)
def read_number(text: str) -> NumberReading:
    """Read a number token's text as tbsim does, noting where TeamBots 2.0e reads it differently.

    tbsim reads a number as written; for every number that ``Double.toString`` prints in plain
    notation this is exactly TeamBots' value (digits accumulated, re-printed, accumulated again).
    """
    first = accumulate(text)
    java_text = java_double_text(first)
    if "E" not in java_text and "N" not in java_text and "I" not in java_text:
        return NumberReading(accumulate(java_text))
    if "E" in java_text:
        mantissa, _, exponent = java_text.partition("E")
        return NumberReading(first, java_text, accumulate(mantissa), "E" + exponent)
    return NumberReading(first, java_text, None, java_text.lstrip("-"))


def stock_value(text: str) -> float:
    """The value tbsim gives a number token (TeamBots' value wherever TeamBots can read it)."""
    return read_number(text).value


def java_long(value: float) -> int:
    """Java's ``(long) value``: toward zero, saturating, NaN gives 0."""
    if value != value:
        return 0
    if value >= 9.223372036854775807e18:
        return _LONG_MAX
    if value <= -9.223372036854775808e18:
        return _LONG_MIN
    return int(value)


def java_int(value: float) -> int:
    """Java's ``(int) value``: toward zero, saturating, NaN gives 0."""
    if value != value:
        return 0
    if value >= _INT_MAX:
        return _INT_MAX
    if value <= _INT_MIN:
        return _INT_MIN
    return int(value)
