"""fdlibm ``log`` (``e_log.c``), bit-identical to Java's StrictMath.log.

Used by java.util.Random.nextGaussian. fdlibm splits x into 2^k·(1+f) with 1+f in [√2/2, √2)
by editing the high word; here :func:`math.frexp` gives the same k and mantissa exactly (also for
subnormals, which fdlibm first scales by 2^54), and the high-word range tests become float
comparisons on the mantissa in [1, 2).

Algorithm: Sun fdlibm 5.3 (Copyright (C) 1993 Sun Microsystems, freely usable with its notice kept).
"""

from __future__ import annotations

from math import frexp as _frexp

from tbsim.jmath._bits import DEFAULT_NAN, from_words

_INF = float("inf")

_LN2_HI = from_words(0x3FE62E42, 0xFEE00000)  # 6.93147180369123816490e-01
_LN2_LO = from_words(0x3DEA39EF, 0x35793C76)  # 1.90821492927058770002e-10
_LG1 = from_words(0x3FE55555, 0x55555593)  # 6.666666666666735130e-01
_LG2 = from_words(0x3FD99999, 0x9997FA04)  # 3.999999999940941908e-01
_LG3 = from_words(0x3FD24924, 0x94229359)  # 2.857142874366239149e-01
_LG4 = from_words(0x3FCC71C5, 0x1D8E78AF)  # 2.222219843214978396e-01
_LG5 = from_words(0x3FC74664, 0x96CB03DE)  # 1.818357216161805012e-01
_LG6 = from_words(0x3FC39A09, 0xD078C69F)  # 1.531383769920937332e-01
_LG7 = from_words(0x3FC2F112, 0xDF3E5244)  # 1.479819860511658591e-01

# Tests on hx, the top 20 fraction bits of the mantissa M in [1, 2), as comparisons on M.
_SQRT2_SPLIT = from_words(0x3FF6A09C)  # hx >= 0x6a09c: M ≳ √2, use M/2 and k+1
_NEAR_ONE_LOW = from_words(0x3FF00001)  # hx == 0: M - 1 < 2^-20
_NEAR_ONE_HIGH = from_words(0x3FFFFFFE)  # hx >= 0xffffe: M/2 - 1 > -2^-20
_HFSQ_LOW = from_words(0x3FF6147A)  # 0x6147a <= hx <= 0x6b851: the 'hfsq' form
_HFSQ_HIGH = from_words(0x3FF6B852)


def log(x: float) -> float:
    """Java ``StrictMath.log`` (fdlibm ``e_log.c``)."""
    if not 0.0 < x < _INF:
        if x == 0.0:
            return -_INF  # -two54/zero
        if x != x or x == _INF:
            return x + x
        return DEFAULT_NAN  # log(negative) = (x-x)/zero
    m, e = _frexp(x)
    big = m + m  # the mantissa in [1, 2)
    k = e - 1
    if big >= _SQRT2_SPLIT:
        f = m - 1.0  # normalised to [√2/2, 1)
        k += 1
    else:
        f = big - 1.0
    if big < _NEAR_ONE_LOW or big >= _NEAR_ONE_HIGH:  # |f| < 2^-20
        if f == 0.0:
            if k == 0:
                return 0.0
            dk = float(k)
            return dk * _LN2_HI + dk * _LN2_LO
        r = f * f * (0.5 - 0.33333333333333333 * f)
        if k == 0:
            return f - r
        dk = float(k)
        return dk * _LN2_HI - ((r - dk * _LN2_LO) - f)
    s = f / (2.0 + f)
    dk = float(k)
    z = s * s
    w = z * z
    t1 = w * (_LG2 + w * (_LG4 + w * _LG6))
    t2 = z * (_LG1 + w * (_LG3 + w * (_LG5 + w * _LG7)))
    r = t2 + t1
    if _HFSQ_LOW <= big < _HFSQ_HIGH:
        hfsq = 0.5 * f * f
        if k == 0:
            return f - (hfsq - s * (hfsq + r))
        return dk * _LN2_HI - ((hfsq - (s * (hfsq + r) + dk * _LN2_LO)) - f)
    if k == 0:
        return f - s * (f - r)
    return dk * _LN2_HI - ((s * (f - r) - dk * _LN2_LO) - f)
