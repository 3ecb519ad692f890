"""IEEE-754 bit helpers for the fdlibm port.

fdlibm reads and writes the two 32-bit halves of a double (``__HI``/``__LO``). The port keeps
that on import-time constants and rare paths only; hot paths compare floats against exact
thresholds built here with :func:`from_words`.
"""

from __future__ import annotations

import struct

_U64 = struct.Struct("<Q")
_F64 = struct.Struct("<d")
_pack_u64 = _U64.pack
_unpack_u64 = _U64.unpack
_pack_f64 = _F64.pack
_unpack_f64 = _F64.unpack


def from_words(high: int, low: int = 0) -> float:
    """The double whose high and low 32-bit words are ``high`` and ``low`` (as fdlibm writes them)."""
    return _unpack_f64(_pack_u64(((high & 0xFFFFFFFF) << 32) | (low & 0xFFFFFFFF)))[0]


def to_bits(x: float) -> int:
    """The 64-bit pattern of ``x`` as an unsigned integer."""
    return _unpack_u64(_pack_f64(x))[0]


def from_bits(bits: int) -> float:
    """The double with the 64-bit pattern ``bits``."""
    return _unpack_f64(_pack_u64(bits & 0xFFFFFFFFFFFFFFFF))[0]


def high_word(x: float) -> int:
    """fdlibm's ``__HI(x)`` as a signed 32-bit integer."""
    hi = _unpack_u64(_pack_f64(x))[0] >> 32
    return hi - 0x100000000 if hi & 0x80000000 else hi


def high_word_bound(high: int) -> float:
    """The smallest non-negative double whose high word exceeds ``high``.

    For every double ``a >= 0``: ``__HI(a) <= high`` exactly when ``a < high_word_bound(high)``,
    which lets a high-word test on ``|x|`` become one float comparison.
    """
    return from_words(high + 1, 0)


#: The platform's default NaN, what ``0.0/0.0`` gives in C (x86-64: sign bit set, 0xfff8...).
DEFAULT_NAN = float("inf") - float("inf")
