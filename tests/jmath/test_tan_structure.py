"""``tan``'s shortcuts give fdlibm's bits: the inlined reduction and kernel equal the literal
``rem_pio2`` + ``__kernel_tan(y0, y1, ±1)``, the float thresholds equal k_tan.c's high-word tests, the
low-word clearing equals zeroing the bits, and tan is odd bit for bit (what reducing |x| relies on)."""

from __future__ import annotations

import math
import struct

from hypothesis import given, settings
from hypothesis import strategies as st

from tbsim.jmath import _tan, _trig
from tbsim.jmath import fdlibm_py as fdlibm  # the pure-Python port whose fast paths these check
from tbsim.jmath._bits import from_bits, high_word, to_bits

finite = st.floats(allow_nan=False, allow_infinity=False)
angles = st.floats(min_value=-400.0, max_value=400.0)


def bits(x: float) -> int:
    return struct.unpack(">Q", struct.pack(">d", x))[0]


def _reference_tan(x: float) -> float:
    """s_tan.c step by step: no reduction for high word ≤ 0x3fe921fb, else rem_pio2 and the kernel."""
    if high_word(x) & 0x7FFFFFFF <= 0x3FE921FB:
        return _tan.kernel_tan(x, 0.0, 1)
    n, y0, y1 = _trig.rem_pio2(x)
    return _tan.kernel_tan(y0, y1, 1 - ((n & 1) << 1))


@given(angles)
@settings(max_examples=3000)
def test_inlined_tan_equals_reduction_plus_kernel(x: float) -> None:
    assert bits(fdlibm.tan(x)) == bits(_reference_tan(x))


@given(finite)
@settings(max_examples=1500)
def test_inlined_tan_equals_reduction_plus_kernel_anywhere(x: float) -> None:
    assert bits(fdlibm.tan(x)) == bits(_reference_tan(x))


@given(st.integers(-2000, 2000), st.integers(-4, 4))
@settings(max_examples=1500)
def test_inlined_tan_near_multiples_of_pi_over_4(k: int, ulps: int) -> None:
    """Where the reduced argument is tiny (the careful -1/x path) or near ±π/4 (the 0.6744 branch)."""
    x = from_bits(to_bits(k * (math.pi / 4)) + ulps) if k else ulps * 5e-324
    assert bits(fdlibm.tan(x)) == bits(_reference_tan(x))


@given(finite)
@settings(max_examples=1500)
def test_tan_is_odd_bit_for_bit(x: float) -> None:
    assert bits(fdlibm.tan(-x)) == bits(-fdlibm.tan(x))
    assert bits(_reference_tan(-x)) == bits(-_reference_tan(x))


@given(finite.filter(lambda v: abs(v) >= 2.0**-1042))
@settings(max_examples=1500)
def test_clear_low_word_zeroes_the_low_32_bits(w: float) -> None:
    assert bits(_tan.clear_low_word(w)) == bits(w) & 0xFFFFFFFF00000000


def test_thresholds_are_the_high_word_tests() -> None:
    for bound, high in ((_tan._TAN_TINY, 0x3E300000), (_tan._TAN_BIG, 0x3FE59428)):
        below = math.nextafter(bound, 0.0)
        assert high_word(bound) == high and high_word(below) == high - 1


def test_kernel_tan_at_zero_with_iy_minus_one_is_plus_infinity() -> None:
    # k_tan.c: x = ±0 and iy = -1 give one/fabs(x) (unreachable from tan, kept in the reference form)
    assert _tan.kernel_tan(0.0, 0.0, -1) == math.inf
    assert _tan.kernel_tan(-0.0, 0.0, -1) == math.inf
