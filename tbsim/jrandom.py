"""``java.util.Random``, exactly (spec §9): the 48-bit linear congruential generator behind the
ball's noise and every other random draw in TeamBots.

All values equal Java's for the same seed and call sequence; ``next_gaussian`` uses the fdlibm
``log`` from :mod:`tbsim.jmath.fdlibm` directly (whatever math mode the process runs in) so that
Gaussians are always Java's bits.
"""

from __future__ import annotations

import os
from math import sqrt as _sqrt

from tbsim.jmath.fdlibm import log as _strict_log

MULTIPLIER = 0x5DEECE66D
INCREMENT = 0xB
MASK = (1 << 48) - 1
_FLOAT_UNIT = 1.0 / (1 << 24)  # 2^-24


class JavaRandom:
    """A ``java.util.Random``: same seeding, same sequence, same values."""

    __slots__ = ("_seed", "_next_gaussian", "_have_next_gaussian")

    def __init__(self, seed: int | None = None) -> None:
        """Seed as ``new Random(seed)``; with no seed, an unpredictable one (like ``new Random()``)."""
        if seed is None:
            seed = int.from_bytes(os.urandom(8), "little", signed=True)
        self._seed = 0
        self._next_gaussian = 0.0
        self._have_next_gaussian = False
        self.set_seed(seed)

    def set_seed(self, seed: int) -> None:
        """``setSeed(long)``: scramble the low 48 bits of the signed 64-bit seed; forget the stored Gaussian."""
        self._seed = (seed ^ MULTIPLIER) & MASK
        self._have_next_gaussian = False

    def next(self, bits: int) -> int:
        """``next(bits)``: advance the state, return its top ``bits`` bits as a signed 32-bit int."""
        s = (self._seed * MULTIPLIER + INCREMENT) & MASK
        self._seed = s
        r = s >> (48 - bits)
        return r - 0x100000000 if r & 0x80000000 else r

    def next_int(self, bound: int | None = None) -> int:
        """``nextInt()`` (any signed 32-bit value) or ``nextInt(bound)`` (uniform in [0, bound))."""
        if bound is None:
            return self.next(32)
        if bound <= 0:
            raise ValueError("bound must be positive")
        if bound & -bound == bound:  # a power of two: the top bits
            return (bound * self.next(31)) >> 31
        limit = 0x80000000 - bound  # reject b when b - b % bound + bound - 1 overflows int
        while True:
            b = self.next(31)
            v = b % bound
            if b - v <= limit:
                return v

    def next_long(self) -> int:
        """``nextLong()``: ``(next(32) << 32) + next(32)`` wrapped to a signed 64-bit value."""
        v = ((self.next(32) << 32) + self.next(32)) & 0xFFFFFFFFFFFFFFFF
        return v - 0x10000000000000000 if v & 0x8000000000000000 else v

    def next_boolean(self) -> bool:
        """``nextBoolean()``."""
        return self.next(1) != 0

    def next_float(self) -> float:
        """``nextFloat()``: a single-precision value in [0, 1), returned as the equal double."""
        return self.next(24) * _FLOAT_UNIT

    def next_double(self) -> float:
        """``nextDouble()``: ``(next(26)·2^27 + next(27))·2^-53``, in [0, 1)."""
        s1 = (self._seed * 0x5DEECE66D + 0xB) & 0xFFFFFFFFFFFF
        s2 = (s1 * 0x5DEECE66D + 0xB) & 0xFFFFFFFFFFFF
        self._seed = s2
        # next(26)·2^-26 + next(27)·2^-53: both terms and their sum are exact, so this equals
        # Java's (next(26)·2^27 + next(27))·2^-53.
        return (s1 >> 22) * 1.4901161193847656e-08 + (s2 >> 21) * 1.1102230246251565e-16

    def next_gaussian(self) -> float:
        """``nextGaussian()``: the polar method, returning the stored second value every other call."""
        if self._have_next_gaussian:
            self._have_next_gaussian = False
            return self._next_gaussian
        next_double = self.next_double
        while True:
            v1 = 2.0 * next_double() - 1.0
            v2 = 2.0 * next_double() - 1.0
            s = v1 * v1 + v2 * v2
            if 0.0 < s < 1.0:
                break
        multiplier = _sqrt(-2.0 * _strict_log(s) / s)
        self._next_gaussian = v2 * multiplier
        self._have_next_gaussian = True
        return v1 * multiplier
