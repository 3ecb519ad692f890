"""The port's internal shortcuts give fdlibm's bits: inlined fast paths equal the step-by-step
reference forms, float thresholds equal the high-word tests, and the tables are the true bits of
2/π and π/2 (computed here independently from Machin's formula)."""

from __future__ import annotations

import math
import struct
from fractions import Fraction

from hypothesis import given, settings
from hypothesis import strategies as st

from tbsim.jmath import _inverse, _rem_pio2_large, _trig
from tbsim.jmath import fdlibm_py as fdlibm  # the pure-Python port whose fast paths these check
from tbsim.jmath._bits import from_words, high_word, high_word_bound

finite = st.floats(allow_nan=False, allow_infinity=False)
angles = st.floats(min_value=-400.0, max_value=400.0)
coords = st.floats(min_value=-3.0, max_value=3.0)


def bits(x: float) -> int:
    return struct.unpack(">Q", struct.pack(">d", x))[0]


def _pi_scaled(nbits: int) -> int:
    """floor(π·2^nbits) (to within one unit), by Machin's formula in integers."""
    guard = nbits + 32
    one = 1 << guard

    def arctan_inv(m: int) -> int:
        total = term = one // m
        k, m2, sign = 1, m * m, -1
        while term:
            term //= m2
            total += sign * (term // (2 * k + 1))
            k += 1
            sign = -sign
        return total

    return (16 * arctan_inv(5) - 4 * arctan_inv(239)) >> 32


def test_two_over_pi_table_is_the_bits_of_2_over_pi() -> None:
    n = 24 * len(_rem_pio2_large.TWO_OVER_PI)
    pi = _pi_scaled(n + 64)
    two_over_pi = (1 << (2 * n + 65)) // pi  # floor(2/π · 2^n), up to guard bits
    chunks = [(two_over_pi >> (n - 24 * (i + 1))) & 0xFFFFFF for i in range(len(_rem_pio2_large.TWO_OVER_PI))]
    assert tuple(chunks) == _rem_pio2_large.TWO_OVER_PI


def test_pio2_pieces_are_consecutive_24_bit_slices_of_pi_over_2() -> None:
    pio2 = Fraction(_pi_scaled(300), 1 << 301)
    rest = pio2
    for i, piece in enumerate(_rem_pio2_large.PIO2_PIECES):
        scale = 1 << (23 + 24 * i)
        want = Fraction(math.floor(rest * scale), scale)
        assert Fraction(piece) == want, i
        rest -= want


def test_npio2_table_holds_high_words_of_multiples_of_pi_over_2() -> None:
    for n, hw in enumerate(_trig.NPIO2_HW, start=1):
        assert high_word(n * (math.pi / 2)) == hw or high_word(float(Fraction(_pi_scaled(200), 1 << 201) * n)) == hw


def test_high_word_bound_is_exact() -> None:
    for h in (0x3FE921FB, 0x413921FB, 0x3C600000):
        b = high_word_bound(h)
        below = math.nextafter(b, 0.0)
        assert high_word(b) == h + 1 and high_word(below) == h
        assert from_words(h, 0xFFFFFFFF) == below


@given(angles)
@settings(max_examples=3000)
def test_inlined_sin_cos_equal_reduction_plus_kernels(x: float) -> None:
    ax = abs(x)
    if ax < _trig._PIO4_BOUND:
        return
    n, y0, y1 = _trig.rem_pio2(x)
    ks, kc = _trig.kernel_sin(y0, y1), _trig.kernel_cos(y0, y1)
    want_sin = (ks, kc, -ks, -kc)[n & 3]
    want_cos = (kc, -ks, -kc, ks)[n & 3]
    assert bits(fdlibm.sin(x)) == bits(want_sin)
    assert bits(fdlibm.cos(x)) == bits(want_cos)


@given(finite)
@settings(max_examples=2000)
def test_sin_is_odd_and_cos_even_bit_for_bit(x: float) -> None:
    assert bits(fdlibm.sin(-x)) == bits(-fdlibm.sin(x))
    assert bits(fdlibm.cos(-x)) == bits(fdlibm.cos(x))


@given(coords, coords)
@settings(max_examples=3000)
def test_atan2_fast_path_equals_literal_port(y: float, x: float) -> None:
    assert bits(fdlibm.atan2(y, x)) == bits(_inverse._atan2_general(y, x))


@given(finite, finite)
@settings(max_examples=3000)
def test_atan2_fast_path_equals_literal_port_anywhere(y: float, x: float) -> None:
    assert bits(fdlibm.atan2(y, x)) == bits(_inverse._atan2_general(y, x))


@given(st.floats(min_value=-3.0, max_value=3.0).filter(lambda v: v != 0.0), st.integers(-40, 40))
def test_atan2_around_the_2_pow_60_ratio(x: float, ulps: int) -> None:
    y = x * 2.0**60
    b = bits(y) + ulps
    y = struct.unpack(">d", struct.pack(">Q", b))[0]
    for a, c in ((y, x), (x, y), (-y, x), (y, -x), (x, -y), (-x, -y)):
        assert bits(fdlibm.atan2(a, c)) == bits(_inverse._atan2_general(a, c))


@given(finite)
@settings(max_examples=500)
def test_atan_matches_atan2_with_x_one(y: float) -> None:
    assert bits(_inverse.atan(y)) == bits(fdlibm.atan2(y, 1.0))


_PIO2_EXACT = Fraction(_pi_scaled(2400), 1 << 2401)


@given(st.floats(min_value=2.0**20, max_value=1.7e308))
@settings(max_examples=300)
def test_large_reduction_is_accurate(x: float) -> None:
    n, y0, y1 = _rem_pio2_large.rem_pio2_large(x)
    q = Fraction(x) / _PIO2_EXACT
    k = round(q)
    r = (q - k) * _PIO2_EXACT
    assert (n - k) % 8 == 0
    err = abs(Fraction(y0) + Fraction(y1) - r)
    assert err <= abs(r) * Fraction(1, 1 << 64)  # prec 2 promises 64 bits (about 77-100 seen)


def test_hex_constants_agree_with_their_decimal_comments() -> None:
    """Each coefficient is written twice (high/low words and fdlibm's decimal); they must agree."""
    import re
    from pathlib import Path

    import tbsim.jmath as pkg

    pattern = re.compile(r"from_words\((0x[0-9A-Fa-f]+), (0x[0-9A-Fa-f]+)\),?\s+#[^-\d]*(-?\d\.\d+e[+-]\d+)")
    checked = 0
    for path in Path(pkg.__file__).parent.glob("_*.py"):
        for hi, lo, dec in pattern.findall(path.read_text(encoding="utf-8")):
            assert from_words(int(hi, 16), int(lo, 16)) == float(dec), (path.name, hi, lo, dec)
            checked += 1
    assert checked >= 50
