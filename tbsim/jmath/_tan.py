"""fdlibm ``tan``: ``__ieee754_rem_pio2`` reduction plus the ``__kernel_tan`` polynomial, bit-identical
to Java's StrictMath.

:func:`kernel_tan` is the step-by-step reference form of ``k_tan.c`` (high-word tests and all);
:func:`tan` writes the reduction (as :func:`tbsim.jmath._trig.sin` does) and the kernel out inline,
with the high-word tests replaced by float comparisons against exact thresholds. fdlibm's "clear the
low word" steps (the careful ``-1/(x+r)``) become ``w - fmod(w, 2^32·ulp(w))``: the remainder is
exact, so the difference is ``w`` truncated to its top 21 significant bits, which is what zeroing the
low 32 fraction bits of a normal double does.

Algorithm: Sun fdlibm 5.3 (Copyright (C) 1993, 2004 Sun Microsystems, freely usable with its notice
kept).
"""

from __future__ import annotations

from math import floor as _floor
from math import fmod as _fmod
from math import ulp as _ulp

from tbsim.jmath._bits import from_words, high_word, to_bits
from tbsim.jmath._rem_pio2_large import rem_pio2_large
from tbsim.jmath._trig import (
    _3PIO4_BOUND,
    _INVPIO2,
    _MEDIUM_BOUND,
    _NPIO2_HI,
    _NPIO2_LO,
    _PIO2_1,
    _PIO2_1T,
    _PIO2_2,
    _PIO2_2T,
    _PIO2_HW_HI,
    _PIO2_HW_LO,
    _PIO4_BOUND,
    _rem_pio2_medium,
)

_INF = float("inf")

# __kernel_tan coefficients: tan(x)/x ≈ 1 + T0·x² + T1·x⁴ + … + T12·x²⁶ on [0, 0.67434].
_T0 = from_words(0x3FD55555, 0x55555563)  # 3.33333333333334091986e-01
_T1 = from_words(0x3FC11111, 0x1110FE7A)  # 1.33333333333201242699e-01
_T2 = from_words(0x3FABA1BA, 0x1BB341FE)  # 5.39682539762260521377e-02
_T3 = from_words(0x3F9664F4, 0x8406D637)  # 2.18694882948595424599e-02
_T4 = from_words(0x3F8226E3, 0xE96E8493)  # 8.86323982359930005737e-03
_T5 = from_words(0x3F6D6D22, 0xC9560328)  # 3.59207910759131235356e-03
_T6 = from_words(0x3F57DBC8, 0xFEE08315)  # 1.45620945432529025516e-03
_T7 = from_words(0x3F4344D8, 0xF2F26501)  # 5.88041240820264096874e-04
_T8 = from_words(0x3F3026F7, 0x1A8D1068)  # 2.46463134818469906812e-04
_T9 = from_words(0x3F147E88, 0xA03792A6)  # 7.81794442939557092300e-05
_T10 = from_words(0x3F12B80F, 0x32F0A7E9)  # 7.14072491382608190305e-05
_T11 = from_words(0xBEF375CB, 0xDB605373)  # -1.85586374855275456654e-05
_T12 = from_words(0x3EFB2A70, 0x74BF7AD4)  # 2.59073051863633712884e-05
_PIO4 = from_words(0x3FE921FB, 0x54442D18)  # 7.85398163397448278999e-01
_PIO4LO = from_words(0x3C81A626, 0x33145C07)  # 3.06161699786838301793e-17

# Exact float forms of k_tan.c's high-word tests on |x|.
_TAN_TINY = from_words(0x3E300000)  # ix < 0x3e300000: |x| < 2^-28
_TAN_BIG = from_words(0x3FE59428)  # ix >= 0x3FE59428: |x| >= 0.6744 (tan near ±1, via π/4 - |x|)

#: 2^32: the low word of a normal double holds its 32 lowest significand bits, i.e. 2^32 ulps.
_LOW_WORD_ULPS = 4294967296.0


def clear_low_word(w: float) -> float:
    """``w`` with its low 32-bit word zeroed (fdlibm's ``__LO(w) = 0``), for finite w with |w| ≥ 2^-1042."""
    return w - _fmod(w, _ulp(w) * _LOW_WORD_ULPS)


def kernel_tan(x: float, y: float, iy: int) -> float:
    """fdlibm ``__kernel_tan(x, y, iy)``: tan(x + y) (iy = 1) or -1/tan(x + y) (iy = -1), |x| ≲ π/4."""
    hx = high_word(x)
    ix = hx & 0x7FFFFFFF
    if ix < 0x3E300000:  # |x| < 2^-28 ((int) x == 0 always holds here)
        if ((ix | (to_bits(x) & 0xFFFFFFFF)) | (iy + 1)) == 0:
            return _INF  # one/fabs(±0)
        if iy == 1:
            return x
        z = w = x + y  # -1/(x + y), carefully
        z = clear_low_word(z)
        v = y - (z - x)
        t = a = -1.0 / w
        t = clear_low_word(t)
        s = 1.0 + t * z
        return t + a * (s + t * v)
    if ix >= 0x3FE59428:  # tan(x) = tan(π/4 - (π/4 - x)), computed on |x|
        if hx < 0:
            x = -x
            y = -y
        z = _PIO4 - x
        w = _PIO4LO - y
        x = z + w
        y = 0.0
    z = x * x
    w = z * z
    # x^5·(T1 + x^4·T3 + … + x^20·T11) + x^5·(x^2·(T2 + x^4·T4 + … + x^20·T12))
    r = _T1 + w * (_T3 + w * (_T5 + w * (_T7 + w * (_T9 + w * _T11))))
    v = z * (_T2 + w * (_T4 + w * (_T6 + w * (_T8 + w * (_T10 + w * _T12)))))
    s = z * x
    r = y + z * (s * (r + v) + y)
    r += _T0 * s
    w = x + r
    if ix >= 0x3FE59428:
        v = float(iy)
        return float(1 - ((hx >> 30) & 2)) * (v - 2.0 * (x - (w * w / (w + v) - r)))
    if iy == 1:
        return w
    z = clear_low_word(w)  # -1/(x + r), carefully
    v = r - (z - x)  # z + v = r + x
    t = a = -1.0 / w
    t = clear_low_word(t)
    s = 1.0 + t * z
    return t + a * (s + t * v)


def tan(x: float) -> float:
    """Java ``StrictMath.tan`` (fdlibm ``s_tan.c``).

    fdlibm reduces x and hands the kernel (y0, y1, ±1); the kernel is odd in (x, y) and the
    reduction of -x is the negated reduction of x, so this reduces |x| and restores the sign at
    the end, which gives the same bits (tan(-x) == -tan(x) holds exactly in fdlibm).
    """
    ax = x if x >= 0.0 else -x
    if ax < _PIO4_BOUND:  # no reduction: __kernel_tan(x, 0, 1)
        if ax < _TAN_TINY:
            return x
        n = 0
        y0 = ax
        y1 = 0.0
    elif ax < _3PIO4_BOUND:  # n = 1, with 33 + 53 bits of π/2 (33 + 33 + 53 near π/2)
        n = 1
        z = ax - _PIO2_1
        if _PIO2_HW_LO <= ax < _PIO2_HW_HI:
            z -= _PIO2_2
            y0 = z - _PIO2_2T
            y1 = (z - y0) - _PIO2_2T
        else:
            y0 = z - _PIO2_1T
            y1 = (z - y0) - _PIO2_1T
    elif ax < _MEDIUM_BOUND:
        n = _floor(ax * _INVPIO2 + 0.5)  # = (int) for this positive value
        fn = float(n)
        r = ax - fn * _PIO2_1
        w = fn * _PIO2_1T
        if n < 32 and not _NPIO2_LO[n] <= ax < _NPIO2_HI[n]:  # no cancellation possible
            y0 = r - w
            y1 = (r - y0) - w
        else:
            n, y0, y1 = _rem_pio2_medium(ax, ax)
    elif ax == _INF or x != x:
        return x - x
    else:
        n, y0, y1 = rem_pio2_large(ax)
    # __kernel_tan(y0, y1, 1 - 2·(n & 1))
    a0 = y0 if y0 >= 0.0 else -y0
    if a0 < _TAN_TINY:  # only after a reduction; y0 == 0 cannot happen there
        if not n & 1:
            res = y0
        else:
            w = y0 + y1
            z = w - _fmod(w, _ulp(w) * _LOW_WORD_ULPS)
            v = y1 - (z - y0)
            a = -1.0 / w
            t = a - _fmod(a, _ulp(a) * _LOW_WORD_ULPS)
            res = t + a * ((1.0 + t * z) + t * v)
    elif a0 >= _TAN_BIG:
        if y0 < 0.0:
            xx = (_PIO4 + y0) + (_PIO4LO + y1)
        else:
            xx = (_PIO4 - y0) + (_PIO4LO - y1)
        z = xx * xx
        w = z * z
        r = _T1 + w * (_T3 + w * (_T5 + w * (_T7 + w * (_T9 + w * _T11))))
        v = z * (_T2 + w * (_T4 + w * (_T6 + w * (_T8 + w * (_T10 + w * _T12)))))
        s = z * xx
        r = 0.0 + z * (s * (r + v) + 0.0)
        r += _T0 * s
        w = xx + r
        if n & 1:
            res = -1.0 - 2.0 * (xx - (w * w / (w - 1.0) - r))
        else:
            res = 1.0 - 2.0 * (xx - (w * w / (w + 1.0) - r))
        if y0 < 0.0:
            res = -res
    else:
        z = y0 * y0
        w = z * z
        r = _T1 + w * (_T3 + w * (_T5 + w * (_T7 + w * (_T9 + w * _T11))))
        v = z * (_T2 + w * (_T4 + w * (_T6 + w * (_T8 + w * (_T10 + w * _T12)))))
        s = z * y0
        r = y1 + z * (s * (r + v) + y1)
        r += _T0 * s
        w = y0 + r
        if n & 1:
            z = w - _fmod(w, _ulp(w) * _LOW_WORD_ULPS)
            v = r - (z - y0)
            a = -1.0 / w
            t = a - _fmod(a, _ulp(a) * _LOW_WORD_ULPS)
            res = t + a * ((1.0 + t * z) + t * v)
        else:
            res = w
    return -res if x < 0.0 else res
