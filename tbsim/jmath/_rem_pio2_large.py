"""fdlibm's reduction of huge arguments modulo π/2 (``__kernel_rem_pio2``, used for |x| ≳ 2^19·π/2).

The argument is split into 24-bit pieces and multiplied by the bits of 2/π, also in 24-bit pieces,
with ordinary double arithmetic in fdlibm's order; the fraction is then multiplied back by π/2 in
24-bit pieces and folded into a head ``y0`` and a tail ``y1``. The same operations in the same order
give the same ``y0``/``y1`` bits as fdlibm, which the sin/cos kernels then consume. Only the
double-precision (``prec = 2``) variant that sin and cos use is ported.

Algorithm: Sun fdlibm 5.3 (Copyright (C) 1993 Sun Microsystems, freely usable with its notice kept).
"""

from __future__ import annotations

from math import floor as _floor
from math import frexp as _frexp
from math import ldexp as _ldexp

from tbsim.jmath._bits import from_words

#: 2/π in 24-bit chunks: chunk i holds bits 24i+1 … 24i+24 after the binary point.
TWO_OVER_PI: tuple[int, ...] = (
    0xA2F983, 0x6E4E44, 0x1529FC, 0x2757D1, 0xF534DD, 0xC0DB62,
    0x95993C, 0x439041, 0xFE5163, 0xABDEBB, 0xC561B7, 0x246E3A,
    0x424DD2, 0xE00649, 0x2EEA09, 0xD1921C, 0xFE1DEB, 0x1CB129,
    0xA73EE8, 0x8235F5, 0x2EBB44, 0x84E99C, 0x7026B4, 0x5F7E41,
    0x3991D6, 0x398353, 0x39F49C, 0x845F8B, 0xBDF928, 0x3B1FF8,
    0x97FFDE, 0x05980F, 0xEF2F11, 0x8B5A0A, 0x6D1F6D, 0x367ECF,
    0x27CB09, 0xB74F46, 0x3F669E, 0x5FEA2D, 0x7527BA, 0xC7EBE5,
    0xF17B3D, 0x0739F7, 0x8A5292, 0xEA6BFB, 0x5FB11F, 0x8D5D08,
    0x560330, 0x46FC7B, 0x6BABF0, 0xCFBC20, 0x9AF436, 0x1DA9E3,
    0x91615E, 0xE61B08, 0x659985, 0x5F14A0, 0x68408D, 0xFFD880,
    0x4D7327, 0x310606, 0x1556CA, 0x73A8C9, 0x60E27B, 0xC08C6B,
)

#: π/2 in pieces of 24 bits each (the first piece ends at 2^-23, the next at 2^-47, …).
PIO2_PIECES: tuple[float, ...] = (
    from_words(0x3FF921FB, 0x40000000),
    from_words(0x3E74442D, 0x00000000),
    from_words(0x3CF84698, 0x80000000),
    from_words(0x3B78CC51, 0x60000000),
    from_words(0x39F01B83, 0x80000000),
    from_words(0x387A2520, 0x40000000),
    from_words(0x36E38222, 0x80000000),
    from_words(0x3569F31D, 0x00000000),
)

_TWO24 = 16777216.0
_TWON24 = 5.9604644775390625e-08
_JK = 4  # init_jk[prec] for prec = 2 (double precision): terms of 2/π used initially


def kernel_rem_pio2(x: list[float], e0: int) -> tuple[int, float, float]:
    """fdlibm ``__kernel_rem_pio2`` with prec = 2: (n mod 8, y0, y1) for the 24-bit pieces ``x``.

    The input is ``sum(x[i] * 2^(e0 - 24 i))``; ``x[0]`` is non-zero and every piece is an
    integer below 2^24.
    """
    ipio2 = TWO_OVER_PI
    pio2 = PIO2_PIECES
    jk = jp = _JK
    jx = len(x) - 1
    jv = (e0 - 3) // 24
    if jv < 0:
        jv = 0
    q0 = e0 - 24 * (jv + 1)

    f = [0.0] * 20
    q = [0.0] * 20
    fq = [0.0] * 20
    iq = [0] * 20

    j = jv - jx
    for i in range(jx + jk + 1):
        f[i] = 0.0 if j < 0 else float(ipio2[j])
        j += 1

    for i in range(jk + 1):
        fw = 0.0
        for j in range(jx + 1):
            fw += x[j] * f[jx + i - j]
        q[i] = fw

    jz = jk
    while True:
        # Distill q[] into 24-bit integers iq[], lowest index = most significant.
        i = 0
        z = q[jz]
        for j in range(jz, 0, -1):
            fw = float(int(_TWON24 * z))
            iq[i] = int(z - _TWO24 * fw)
            z = q[j - 1] + fw
            i += 1

        # The integer part n (mod 8) and the fraction.
        z = _ldexp(z, q0)
        z -= 8.0 * _floor(z * 0.125)
        n = int(z)
        z -= float(n)
        ih = 0
        if q0 > 0:
            i = iq[jz - 1] >> (24 - q0)
            n += i
            iq[jz - 1] -= i << (24 - q0)
            ih = iq[jz - 1] >> (23 - q0)
        elif q0 == 0:
            ih = iq[jz - 1] >> 23
        elif z >= 0.5:
            ih = 2

        carry = 0
        if ih > 0:  # fraction > 0.5: take 1 - fraction and round n up
            n += 1
            for i in range(jz):
                j = iq[i]
                if carry == 0:
                    if j != 0:
                        carry = 1
                        iq[i] = 0x1000000 - j
                else:
                    iq[i] = 0xFFFFFF - j
            if q0 == 1:
                iq[jz - 1] &= 0x7FFFFF
            elif q0 == 2:
                iq[jz - 1] &= 0x3FFFFF
            if ih == 2:
                z = 1.0 - z
                if carry != 0:
                    z -= _ldexp(1.0, q0)

        if z == 0.0:
            j = 0
            for i in range(jz - 1, jk - 1, -1):
                j |= iq[i]
            if j == 0:  # the fraction cancelled: bring in more bits of 2/π
                k = 1
                while iq[jk - k] == 0:
                    k += 1
                for i in range(jz + 1, jz + k + 1):
                    f[jx + i] = float(ipio2[jv + i])
                    fw = 0.0
                    for j in range(jx + 1):
                        fw += x[j] * f[jx + i - j]
                    q[i] = fw
                jz += k
                continue
        break

    # Chop off zero terms, or split the last chunk.
    if z == 0.0:
        jz -= 1
        q0 -= 24
        while iq[jz] == 0:
            jz -= 1
            q0 -= 24
    else:
        z = _ldexp(z, -q0)
        if z >= _TWO24:
            fw = float(int(_TWON24 * z))
            iq[jz] = int(z - _TWO24 * fw)
            jz += 1
            q0 += 24
            iq[jz] = int(fw)
        else:
            iq[jz] = int(z)

    # The fraction's chunks as doubles.
    fw = _ldexp(1.0, q0)
    for i in range(jz, -1, -1):
        q[i] = fw * float(iq[i])
        fw *= _TWON24

    # Multiply by π/2.
    for i in range(jz, -1, -1):
        fw = 0.0
        k = 0
        while k <= jp and k <= jz - i:
            fw += pio2[k] * q[i + k]
            k += 1
        fq[jz - i] = fw

    # Fold into head and tail.
    fw = 0.0
    for i in range(jz, -1, -1):
        fw += fq[i]
    y0 = fw if ih == 0 else -fw
    fw = fq[0] - fw
    for i in range(1, jz + 1):
        fw += fq[i]
    y1 = fw if ih == 0 else -fw
    return n & 7, y0, y1


def rem_pio2_large(x: float) -> tuple[int, float, float]:
    """The large-argument branch of fdlibm ``__ieee754_rem_pio2``: (n, y0, y1) with x ≈ nπ/2 + y0 + y1.

    ``x`` must be finite with |x| above 2^19·π/2; the returned n is negated for negative x, as
    fdlibm does (callers use n mod 4).
    """
    ax = -x if x < 0.0 else x
    # e0 = ilogb(|x|) - 23; z = |x| scaled to [2^23, 2^24).
    e0 = _frexp(ax)[1] - 24
    z = _ldexp(ax, -e0)
    tx = [0.0, 0.0, 0.0]
    for i in range(2):
        tx[i] = float(int(z))
        z = (z - tx[i]) * _TWO24
    tx[2] = z
    nx = 3
    while tx[nx - 1] == 0.0:
        nx -= 1
    n, y0, y1 = kernel_rem_pio2(tx[:nx], e0)
    if x < 0.0:
        return -n, -y0, -y1
    return n, y0, y1
