"""fdlibm ``atan``, ``atan2``, ``acos`` and ``asin``, bit-identical to Java's StrictMath (and Math).

``atan2``'s common case (both arguments finite and non-zero, |y/x| well inside 2^±60) runs an
inlined ``atan`` with float-only tests; every other case goes through a literal port of
``e_atan2.c`` that reads high words, so the special cases (signed zeros, infinities, NaN, huge
ratios) are fdlibm's by construction.

Algorithm: Sun fdlibm 5.3 (Copyright (C) 1993 Sun Microsystems, freely usable with its notice kept).
"""

from __future__ import annotations

from math import copysign as _copysign
from math import floor as _floor
from math import frexp as _frexp
from math import ldexp as _ldexp
from math import sqrt as _sqrt

from tbsim.jmath._bits import DEFAULT_NAN, from_bits, from_words, high_word, high_word_bound, to_bits

_INF = float("inf")

# s_atan.c: atan of 0.5, 1, 1.5 and ∞, as head + tail.
_ATANHI = (
    from_words(0x3FDDAC67, 0x0561BB4F),  # 4.63647609000806093515e-01
    from_words(0x3FE921FB, 0x54442D18),  # 7.85398163397448278999e-01
    from_words(0x3FEF730B, 0xD281F69B),  # 9.82793723247329054082e-01
    from_words(0x3FF921FB, 0x54442D18),  # 1.57079632679489655800e+00
)
_ATANLO = (
    from_words(0x3C7A2B7F, 0x222F65E2),  # 2.26987774529616870924e-17
    from_words(0x3C81A626, 0x33145C07),  # 3.06161699786838301793e-17
    from_words(0x3C700788, 0x7AF0CBBD),  # 1.39033110312309984516e-17
    from_words(0x3C91A626, 0x33145C07),  # 6.12323399573676603587e-17
)
_AT0 = from_words(0x3FD55555, 0x5555550D)  # 3.33333333333329318027e-01
_AT1 = from_words(0xBFC99999, 0x9998EBC4)  # -1.99999999998764832476e-01
_AT2 = from_words(0x3FC24924, 0x920083FF)  # 1.42857142725034663711e-01
_AT3 = from_words(0xBFBC71C6, 0xFE231671)  # -1.11111104054623557880e-01
_AT4 = from_words(0x3FB745CD, 0xC54C206E)  # 9.09088713343650656196e-02
_AT5 = from_words(0xBFB3B0F2, 0xAF749A6D)  # -7.69187620504482999495e-02
_AT6 = from_words(0x3FB10D66, 0xA0D03D51)  # 6.66107313738753120669e-02
_AT7 = from_words(0xBFADDE2D, 0x52DEFD9A)  # -5.83357013379057348645e-02
_AT8 = from_words(0x3FA97B4B, 0x24760DEB)  # 4.97687799461593236017e-02
_AT9 = from_words(0xBFA2B444, 0x2C6A6C2F)  # -3.65315727442169155270e-02
_AT10 = from_words(0x3F90AD3A, 0xE322DA11)  # 1.62858201153657823623e-02

# s_atan.c high-word thresholds on |x| as floats (all "ix < H" with a zero low word).
_ATAN_HUGE = from_words(0x44100000)  # 2^66
_ATAN_SMALL = from_words(0x3FDC0000)  # 0.4375
_ATAN_TINY = from_words(0x3E200000)  # 2^-29
_ATAN_7_16 = from_words(0x3FE60000)  # 0.6875 (the comments' 11/16)
_ATAN_19_16 = from_words(0x3FF30000)  # 1.1875
_ATAN_39_16 = from_words(0x40038000)  # 2.4375
_AHI0, _AHI1, _AHI2, _AHI3 = _ATANHI
_ALO0, _ALO1, _ALO2, _ALO3 = _ATANLO

# e_atan2.c constants.
_TINY = 1.0e-300
_PI_O_4 = from_words(0x3FE921FB, 0x54442D18)
_PI_O_2 = from_words(0x3FF921FB, 0x54442D18)
_PI = from_words(0x400921FB, 0x54442D18)
_PI_LO = from_words(0x3CA1A626, 0x33145C07)  # 1.2246467991473531772e-16
#: 2^60: fdlibm's k = (iy - ix) >> 20 (high words of |y|, |x|) exceeds 60 only if |y| > 2^60·|x|
#: and is below -60 only if |x| > 2^60·|y| (shown on the high words; subnormals included; an
#: overflowing product stands for the exact one, which is larger than any double).
_TWO60 = 1152921504606846976.0

# e_acos.c constants.
_PIO2_HI = from_words(0x3FF921FB, 0x54442D18)
_PIO2_LO = from_words(0x3C91A626, 0x33145C07)  # 6.12323399573676603587e-17
_PS0 = from_words(0x3FC55555, 0x55555555)  # 1.66666666666666657415e-01
_PS1 = from_words(0xBFD4D612, 0x03EB6F7D)  # -3.25565818622400915405e-01
_PS2 = from_words(0x3FC9C155, 0x0E884455)  # 2.01212532134862925881e-01
_PS3 = from_words(0xBFA48228, 0xB5688F3B)  # -4.00555345006794114027e-02
_PS4 = from_words(0x3F49EFE0, 0x7501B288)  # 7.91534994289814532176e-04
_PS5 = from_words(0x3F023DE1, 0x0DFDF709)  # 3.47933107596021167570e-05
_QS1 = from_words(0xC0033A27, 0x1C8A2D4B)  # -2.40339491173441421878e+00
_QS2 = from_words(0x40002AE5, 0x9C598AC8)  # 2.02094576023350569471e+00
_QS3 = from_words(0xBFE6066C, 0x1B8D0159)  # -6.88283971605453293030e-01
_QS4 = from_words(0x3FB3B8C5, 0xB12E9282)  # 7.70381505559019352791e-02
_ACOS_TINY = high_word_bound(0x3C600000)  # ix <= 0x3c600000: |x| ~< 2^-57
# e_asin.c: the same rational approximation, plus pi/4 and two thresholds.
_PIO4_HI = from_words(0x3FE921FB, 0x54442D18)  # 7.85398163397448278999e-01
_ASIN_TINY = from_words(0x3E400000)  # ix < 0x3e400000: |x| < 2^-27
_ASIN_NEAR_ONE = from_words(0x3FEF3333)  # ix >= 0x3fef3333: |x| > 0.975


def atan(x: float) -> float:
    """Java ``StrictMath.atan`` (fdlibm ``s_atan.c``)."""
    ax = x if x >= 0.0 else -x
    if not ax < _ATAN_HUGE:  # |x| >= 2^66, or NaN
        if x != x:
            return x + x
        return _AHI3 + _ALO3 if x > 0.0 else -_AHI3 - _ALO3
    if ax < _ATAN_SMALL:
        if ax < _ATAN_TINY:
            return x
        ident = -1
    else:
        negative = x < 0.0
        x = ax
        if ax < _ATAN_19_16:
            if ax < _ATAN_7_16:
                ident = 0
                x = (2.0 * x - 1.0) / (2.0 + x)
            else:
                ident = 1
                x = (x - 1.0) / (x + 1.0)
        elif ax < _ATAN_39_16:
            ident = 2
            x = (x - 1.5) / (1.0 + 1.5 * x)
        else:
            ident = 3
            x = -1.0 / x
    z = x * x
    w = z * z
    s1 = z * (_AT0 + w * (_AT2 + w * (_AT4 + w * (_AT6 + w * (_AT8 + w * _AT10)))))
    s2 = w * (_AT1 + w * (_AT3 + w * (_AT5 + w * (_AT7 + w * _AT9))))
    if ident < 0:
        return x - x * (s1 + s2)
    z = _ATANHI[ident] - ((x * (s1 + s2) - _ATANLO[ident]) - x)
    return -z if negative else z


def atan2(y: float, x: float) -> float:
    """Java ``StrictMath.atan2(y, x)`` (fdlibm ``e_atan2.c``)."""
    ax = x if x >= 0.0 else -x
    ay = y if y >= 0.0 else -y
    # Fast path: 2^-60 < |y/x| < 2^60, tested exactly by the two products. They fail for any NaN,
    # zero or infinite argument, and they imply fdlibm's -60 <= k <= 60. x = 1 needs no special
    # case here: fdlibm's atan(y) then gives the same bits as the code below.
    if ay < ax * _TWO60 and ax < ay * _TWO60:
        # atan(|y/x|), inlined; |y/x| is within [2^-60, 2^60] here.
        t = ay / ax
        if t < _ATAN_SMALL:
            if t < _ATAN_TINY:
                z = t
            else:
                zz = t * t
                w = zz * zz
                s1 = zz * (_AT0 + w * (_AT2 + w * (_AT4 + w * (_AT6 + w * (_AT8 + w * _AT10)))))
                s2 = w * (_AT1 + w * (_AT3 + w * (_AT5 + w * (_AT7 + w * _AT9))))
                z = t - t * (s1 + s2)
        else:
            if t < _ATAN_19_16:
                if t < _ATAN_7_16:
                    hi = _AHI0
                    lo = _ALO0
                    t = (2.0 * t - 1.0) / (2.0 + t)
                else:
                    hi = _AHI1
                    lo = _ALO1
                    t = (t - 1.0) / (t + 1.0)
            elif t < _ATAN_39_16:
                hi = _AHI2
                lo = _ALO2
                t = (t - 1.5) / (1.0 + 1.5 * t)
            else:
                hi = _AHI3
                lo = _ALO3
                t = -1.0 / t
            zz = t * t
            w = zz * zz
            s1 = zz * (_AT0 + w * (_AT2 + w * (_AT4 + w * (_AT6 + w * (_AT8 + w * _AT10)))))
            s2 = w * (_AT1 + w * (_AT3 + w * (_AT5 + w * (_AT7 + w * _AT9))))
            z = hi - ((t * (s1 + s2) - lo) - t)
        if x > 0.0:
            return z if y > 0.0 else -z
        if y > 0.0:
            return _PI - (z - _PI_LO)
        return (z - _PI_LO) - _PI
    return _atan2_general(y, x)


def _atan2_general(y: float, x: float) -> float:
    """``e_atan2.c`` step by step, for the cases the fast path of :func:`atan2` leaves out."""
    if x != x or y != y:
        return x + y
    if x == 1.0:
        return atan(y)
    m = (1 if _copysign(1.0, y) < 0.0 else 0) | (2 if _copysign(1.0, x) < 0.0 else 0)
    if y == 0.0:
        if m <= 1:
            return y  # atan(±0, +anything) = ±0
        return _PI + _TINY if m == 2 else -_PI - _TINY
    if x == 0.0:
        return -_PI_O_2 - _TINY if y < 0.0 else _PI_O_2 + _TINY
    ax = -x if x < 0.0 else x
    ay = -y if y < 0.0 else y
    if ax == _INF:
        if ay == _INF:
            if m == 0:
                return _PI_O_4 + _TINY
            if m == 1:
                return -_PI_O_4 - _TINY
            if m == 2:
                return 3.0 * _PI_O_4 + _TINY
            return -3.0 * _PI_O_4 - _TINY
        if m == 0:
            return 0.0
        if m == 1:
            return -0.0
        if m == 2:
            return _PI + _TINY
        return -_PI - _TINY
    if ay == _INF:
        return -_PI_O_2 - _TINY if y < 0.0 else _PI_O_2 + _TINY
    k = ((high_word(y) & 0x7FFFFFFF) - (high_word(x) & 0x7FFFFFFF)) >> 20
    if k > 60:  # |y/x| > 2^60
        z = _PI_O_2 + 0.5 * _PI_LO
    elif x < 0.0 and k < -60:  # |y|/x < -2^60
        z = 0.0
    else:
        z = atan(abs(y / x))
    if m == 0:
        return z
    if m == 1:
        return -z
    if m == 2:
        return _PI - (z - _PI_LO)
    return (z - _PI_LO) - _PI


def acos(x: float) -> float:
    """Java ``StrictMath.acos`` (fdlibm ``e_acos.c``)."""
    ax = x if x >= 0.0 else -x
    if ax < 0.5:
        if ax < _ACOS_TINY:
            return _PIO2_HI + _PIO2_LO
        z = x * x
        p = z * (_PS0 + z * (_PS1 + z * (_PS2 + z * (_PS3 + z * (_PS4 + z * _PS5)))))
        q = 1.0 + z * (_QS1 + z * (_QS2 + z * (_QS3 + z * _QS4)))
        r = p / q
        return _PIO2_HI - (x - (_PIO2_LO - x * r))
    if ax < 1.0:
        if x < 0.0:
            z = (1.0 + x) * 0.5
            p = z * (_PS0 + z * (_PS1 + z * (_PS2 + z * (_PS3 + z * (_PS4 + z * _PS5)))))
            q = 1.0 + z * (_QS1 + z * (_QS2 + z * (_QS3 + z * _QS4)))
            s = _sqrt(z)
            r = p / q
            w = r * s - _PIO2_LO
            return _PI - 2.0 * (s + w)
        z = (1.0 - x) * 0.5
        s = _sqrt(z)
        # df = s with its low word cleared: keep 1 + 20 significant bits.
        m, e = _frexp(s)
        df = _ldexp(float(_floor(m * 2097152.0)), e - 21)
        c = (z - df * df) / (s + df)
        p = z * (_PS0 + z * (_PS1 + z * (_PS2 + z * (_PS3 + z * (_PS4 + z * _PS5)))))
        q = 1.0 + z * (_QS1 + z * (_QS2 + z * (_QS3 + z * _QS4)))
        r = p / q
        w = r * s + c
        return 2.0 * (df + w)
    if x == 1.0:
        return 0.0
    if x == -1.0:
        return _PI + 2.0 * _PIO2_LO
    if x != x:
        return x + x
    return DEFAULT_NAN  # |x| > 1: (x-x)/(x-x)


def asin(x: float) -> float:
    """Java ``StrictMath.asin`` (fdlibm ``e_asin.c``; ``Math.asin`` delegates to it)."""
    ax = x if x >= 0.0 else -x
    if ax < 0.5:
        if ax < _ASIN_TINY:
            return x  # huge + x > one always holds: x itself (signed zeros kept)
        t = x * x
        p = t * (_PS0 + t * (_PS1 + t * (_PS2 + t * (_PS3 + t * (_PS4 + t * _PS5)))))
        q = 1.0 + t * (_QS1 + t * (_QS2 + t * (_QS3 + t * _QS4)))
        w = p / q
        return x + x * w
    if ax < 1.0:
        w = 1.0 - ax
        t = w * 0.5
        p = t * (_PS0 + t * (_PS1 + t * (_PS2 + t * (_PS3 + t * (_PS4 + t * _PS5)))))
        q = 1.0 + t * (_QS1 + t * (_QS2 + t * (_QS3 + t * _QS4)))
        s = _sqrt(t)
        if ax >= _ASIN_NEAR_ONE:
            w = p / q
            t = _PIO2_HI - (2.0 * (s + s * w) - _PIO2_LO)
        else:
            w = from_bits(to_bits(s) & 0xFFFFFFFF00000000)  # s with its low word cleared
            c = (t - w * w) / (s + w)
            r = p / q
            p = 2.0 * s * r - (_PIO2_LO - 2.0 * c)
            q = _PIO4_HI - 2.0 * w
            t = _PIO4_HI - (p - q)
        return t if x > 0.0 else -t
    if ax == 1.0:
        return x * _PIO2_HI + x * _PIO2_LO
    if x != x:
        return x + x  # (x-x)/(x-x) of a NaN: the NaN itself
    return DEFAULT_NAN  # |x| > 1
