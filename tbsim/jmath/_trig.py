"""fdlibm ``sin`` and ``cos``: ``__ieee754_rem_pio2`` reduction plus the ``__kernel_sin``/``__kernel_cos``
polynomials, bit-identical to Java's StrictMath.

The hot paths (|x| ≤ π/4, the n = ±1 band up to 3π/4, and the medium band up to 2^19·π/2 that
covers all simulator angles) are written out in each public function, with fdlibm's high-word tests
replaced by float comparisons against exact thresholds, so that no struct packing happens there.
Polynomials are evaluated in fdlibm's order, which the bit-exactness needs.

Algorithm: Sun fdlibm 5.3 (Copyright (C) 1993 Sun Microsystems, freely usable with its notice kept).
"""

from __future__ import annotations

from math import floor as _floor
from math import frexp as _frexp

from tbsim.jmath._bits import from_words, high_word_bound
from tbsim.jmath._rem_pio2_large import rem_pio2_large

_INF = float("inf")

# __kernel_sin coefficients.
_S1 = from_words(0xBFC55555, 0x55555549)  # -1.66666666666666324348e-01
_S2 = from_words(0x3F811111, 0x1110F8A6)  # 8.33333333332248946124e-03
_S3 = from_words(0xBF2A01A0, 0x19C161D5)  # -1.98412698298579493134e-04
_S4 = from_words(0x3EC71DE3, 0x57B1FE7D)  # 2.75573137070700676789e-06
_S5 = from_words(0xBE5AE5E6, 0x8A2B9CEB)  # -2.50507602534068634195e-08
_S6 = from_words(0x3DE5D93A, 0x5ACFD57C)  # 1.58969099521155010221e-10

# __kernel_cos coefficients.
_C1 = from_words(0x3FA55555, 0x5555554C)  # 4.16666666666666019037e-02
_C2 = from_words(0xBF56C16C, 0x16C15177)  # -1.38888888888741095749e-03
_C3 = from_words(0x3EFA01A0, 0x19CB1590)  # 2.48015872894767294178e-05
_C4 = from_words(0xBE927E4F, 0x809C52AD)  # -2.75573143513906633035e-07
_C5 = from_words(0x3E21EE9E, 0xBDB4B1C4)  # 2.08757232129817482790e-09
_C6 = from_words(0xBDA8FAE9, 0xBE8838D4)  # -1.13596475577881948265e-11

# __ieee754_rem_pio2 constants: π/2 as 33 + 33 + 33 + 53 bits, and 2/π.
_INVPIO2 = from_words(0x3FE45F30, 0x6DC9C883)  # 6.36619772367581382433e-01
_PIO2_1 = from_words(0x3FF921FB, 0x54400000)  # 1.57079632673412561417e+00
_PIO2_1T = from_words(0x3DD0B461, 0x1A626331)  # 6.07710050650619224932e-11
_PIO2_2 = from_words(0x3DD0B461, 0x1A600000)  # 6.07710050630396597660e-11
_PIO2_2T = from_words(0x3BA3198A, 0x2E037073)  # 2.02226624879595063154e-21
_PIO2_3 = from_words(0x3BA3198A, 0x2E000000)  # 2.02226624871116645580e-21
_PIO2_3T = from_words(0x397B839A, 0x252049C1)  # 8.47842766036889956997e-32

#: High words of n·π/2 for n = 1 … 32 (fdlibm's npio2_hw): where the quick medium reduction
#: could cancel.
NPIO2_HW: tuple[int, ...] = (
    0x3FF921FB, 0x400921FB, 0x4012D97C, 0x401921FB, 0x401F6A7A, 0x4022D97C,
    0x4025FDBB, 0x402921FB, 0x402C463A, 0x402F6A7A, 0x4031475C, 0x4032D97C,
    0x40346B9C, 0x4035FDBB, 0x40378FDB, 0x403921FB, 0x403AB41B, 0x403C463A,
    0x403DD85A, 0x403F6A7A, 0x40407E4C, 0x4041475C, 0x4042106C, 0x4042D97C,
    0x4043A28C, 0x40446B9C, 0x404534AC, 0x4045FDBB, 0x4046C6CB, 0x40478FDB,
    0x404858EB, 0x404921FB,
)
# __HI(|x|) == NPIO2_HW[n-1]  <=>  _NPIO2_LO[n] <= |x| < _NPIO2_HI[n]   (index 0 unused).
_NPIO2_LO = (0.0,) + tuple(from_words(h) for h in NPIO2_HW[:31])
_NPIO2_HI = (0.0,) + tuple(from_words(h + 1) for h in NPIO2_HW[:31])

# Exact float forms of fdlibm's high-word tests on |x|.
_TINY_BOUND = from_words(0x3E400000)  # ix < 0x3e400000: |x| < 2^-27
_COS_SMALL_BOUND = from_words(0x3FD33333)  # ix < 0x3FD33333: |x| < ~0.3
_COS_BIG_BOUND = high_word_bound(0x3FE90000)  # ix > 0x3fe90000: |x| > 0.78125 (by high word)
_PIO4_BOUND = high_word_bound(0x3FE921FB)  # ix <= 0x3fe921fb: |x| ~<= π/4
_3PIO4_BOUND = from_words(0x4002D97C)  # ix < 0x4002d97c: |x| < 3π/4
_PIO2_HW_LO = from_words(0x3FF921FB)  # ix == 0x3ff921fb: |x| near π/2
_PIO2_HW_HI = from_words(0x3FF921FC)
_MEDIUM_BOUND = high_word_bound(0x413921FB)  # ix <= 0x413921fb: |x| ~<= 2^19·π/2


def kernel_sin(x: float, y: float) -> float:
    """fdlibm ``__kernel_sin(x, y, 1)``: sin(x + y) for |x| ≤ π/4, y the tail of x."""
    if -_TINY_BOUND < x < _TINY_BOUND:
        return x
    z = x * x
    v = z * x
    r = _S2 + z * (_S3 + z * (_S4 + z * (_S5 + z * _S6)))
    return x - ((z * (0.5 * y - v * r) - y) - v * _S1)


def kernel_cos(x: float, y: float) -> float:
    """fdlibm ``__kernel_cos(x, y)``: cos(x + y) for |x| ≤ π/4, y the tail of x."""
    ax = x if x >= 0.0 else -x
    if ax < _TINY_BOUND:
        return 1.0
    z = x * x
    r = z * (_C1 + z * (_C2 + z * (_C3 + z * (_C4 + z * (_C5 + z * _C6)))))
    if ax < _COS_SMALL_BOUND:
        return 1.0 - (0.5 * z - (z * r - x * y))
    if ax >= _COS_BIG_BOUND:
        qx = 0.28125
    elif ax < 0.5:  # qx = |x|/4 with its low word cleared (20 fraction bits kept)
        qx = float(_floor(ax * 4194304.0)) * 5.9604644775390625e-08
    else:
        qx = float(_floor(ax * 2097152.0)) * 1.1920928955078125e-07
    hz = 0.5 * z - qx
    a = 1.0 - qx
    return a - (hz - (z * r - x * y))


def rem_pio2(x: float) -> tuple[int, float, float]:
    """fdlibm ``__ieee754_rem_pio2`` for finite |x| > π/4: (n, y0, y1) with x ≈ n·π/2 + y0 + y1."""
    ax = x if x >= 0.0 else -x
    if ax < _3PIO4_BOUND:
        if x > 0.0:
            z = x - _PIO2_1
            if _PIO2_HW_LO <= ax < _PIO2_HW_HI:
                z -= _PIO2_2
                y0 = z - _PIO2_2T
                return 1, y0, (z - y0) - _PIO2_2T
            y0 = z - _PIO2_1T
            return 1, y0, (z - y0) - _PIO2_1T
        z = x + _PIO2_1
        if _PIO2_HW_LO <= ax < _PIO2_HW_HI:
            z += _PIO2_2
            y0 = z + _PIO2_2T
            return -1, y0, (z - y0) + _PIO2_2T
        y0 = z + _PIO2_1T
        return -1, y0, (z - y0) + _PIO2_1T
    if ax < _MEDIUM_BOUND:
        return _rem_pio2_medium(x, ax)
    return rem_pio2_large(x)


def _rem_pio2_medium(x: float, ax: float) -> tuple[int, float, float]:
    """The medium branch of ``__ieee754_rem_pio2`` (3π/4 ≤ |x| ≲ 2^19·π/2)."""
    n = _floor(ax * _INVPIO2 + 0.5)  # = (int) for this positive value
    fn = float(n)
    r = ax - fn * _PIO2_1
    w = fn * _PIO2_1T  # first round good to 85 bits
    y0 = r - w
    if n >= 32 or _NPIO2_LO[n] <= ax < _NPIO2_HI[n]:
        # Possible cancellation: compare exponents (fdlibm: (ix >> 20) - exponent of y0).
        ex = _frexp(ax)[1]
        if ex - _frexp(y0)[1] > 16:  # second round, good to 118 bits
            t = r
            w = fn * _PIO2_2
            r = t - w
            w = fn * _PIO2_2T - ((t - r) - w)
            y0 = r - w
            if ex - _frexp(y0)[1] > 49:  # third round, 151 bits
                t = r
                w = fn * _PIO2_3
                r = t - w
                w = fn * _PIO2_3T - ((t - r) - w)
                y0 = r - w
    y1 = (r - y0) - w
    if x < 0.0:
        return -n, -y0, -y1
    return n, y0, y1


# sin and cos below are the fdlibm routines with rem_pio2 and the kernels written out inline (the
# reference forms are the functions above, which the rare paths still use). fdlibm reduces |x| and
# negates y0, y1 (and n) for negative x; since both kernels are symmetric under that negation,
# reducing |x| and fixing the sign at the end gives the same bits: sin(-x) == -sin(x) and
# cos(-x) == cos(x) hold exactly in fdlibm.


def sin(x: float) -> float:
    """Java ``StrictMath.sin`` (fdlibm ``s_sin.c``)."""
    ax = x if x >= 0.0 else -x
    if ax < _PIO4_BOUND:  # no reduction: __kernel_sin(x, 0, 0)
        if ax < _TINY_BOUND:
            return x
        z = x * x
        v = z * x
        r = _S2 + z * (_S3 + z * (_S4 + z * (_S5 + z * _S6)))
        return x + v * (_S1 + z * r)
    if ax < _3PIO4_BOUND:  # n = 1, with 33 + 53 bits of π/2 (33 + 33 + 53 near π/2)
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
    if n & 1:  # __kernel_cos(y0, y1)
        a0 = y0 if y0 >= 0.0 else -y0
        if a0 < _TINY_BOUND:
            res = 1.0
        else:
            z = y0 * y0
            r = z * (_C1 + z * (_C2 + z * (_C3 + z * (_C4 + z * (_C5 + z * _C6)))))
            if a0 < _COS_SMALL_BOUND:
                res = 1.0 - (0.5 * z - (z * r - y0 * y1))
            else:
                if a0 >= _COS_BIG_BOUND:
                    qx = 0.28125
                elif a0 < 0.5:
                    qx = float(_floor(a0 * 4194304.0)) * 5.9604644775390625e-08
                else:
                    qx = float(_floor(a0 * 2097152.0)) * 1.1920928955078125e-07
                res = (1.0 - qx) - ((0.5 * z - qx) - (z * r - y0 * y1))
    elif -_TINY_BOUND < y0 < _TINY_BOUND:  # __kernel_sin(y0, y1, 1)
        res = y0
    else:
        z = y0 * y0
        v = z * y0
        r = _S2 + z * (_S3 + z * (_S4 + z * (_S5 + z * _S6)))
        res = y0 - ((z * (0.5 * y1 - v * r) - y1) - v * _S1)
    if n & 2:
        res = -res
    return -res if x < 0.0 else res


def cos(x: float) -> float:
    """Java ``StrictMath.cos`` (fdlibm ``s_cos.c``)."""
    ax = x if x >= 0.0 else -x
    if ax < _PIO4_BOUND:  # no reduction: __kernel_cos(x, 0)
        if ax < _TINY_BOUND:
            return 1.0
        z = x * x
        r = z * (_C1 + z * (_C2 + z * (_C3 + z * (_C4 + z * (_C5 + z * _C6)))))
        if ax < _COS_SMALL_BOUND:
            return 1.0 - (0.5 * z - z * r)
        if ax >= _COS_BIG_BOUND:
            qx = 0.28125
        elif ax < 0.5:
            qx = float(_floor(ax * 4194304.0)) * 5.9604644775390625e-08
        else:
            qx = float(_floor(ax * 2097152.0)) * 1.1920928955078125e-07
        return (1.0 - qx) - ((0.5 * z - qx) - z * r)
    if ax < _3PIO4_BOUND:  # n = 1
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
        if n < 32 and not _NPIO2_LO[n] <= ax < _NPIO2_HI[n]:
            y0 = r - w
            y1 = (r - y0) - w
        else:
            n, y0, y1 = _rem_pio2_medium(ax, ax)
    elif ax == _INF or x != x:
        return x - x
    else:
        n, y0, y1 = rem_pio2_large(ax)
    if n & 1:  # __kernel_sin(y0, y1, 1)
        if -_TINY_BOUND < y0 < _TINY_BOUND:
            res = y0
        else:
            z = y0 * y0
            v = z * y0
            r = _S2 + z * (_S3 + z * (_S4 + z * (_S5 + z * _S6)))
            res = y0 - ((z * (0.5 * y1 - v * r) - y1) - v * _S1)
    else:  # __kernel_cos(y0, y1)
        a0 = y0 if y0 >= 0.0 else -y0
        if a0 < _TINY_BOUND:
            res = 1.0
        else:
            z = y0 * y0
            r = z * (_C1 + z * (_C2 + z * (_C3 + z * (_C4 + z * (_C5 + z * _C6)))))
            if a0 < _COS_SMALL_BOUND:
                res = 1.0 - (0.5 * z - (z * r - y0 * y1))
            else:
                if a0 >= _COS_BIG_BOUND:
                    qx = 0.28125
                elif a0 < 0.5:
                    qx = float(_floor(a0 * 4194304.0)) * 5.9604644775390625e-08
                else:
                    qx = float(_floor(a0 * 2097152.0)) * 1.1920928955078125e-07
                res = (1.0 - qx) - ((0.5 * z - qx) - (z * r - y0 * y1))
    # cos: n mod 4 = 0 -> kc, 1 -> -ks, 2 -> -kc, 3 -> ks
    return -res if (n + 1) & 2 else res
