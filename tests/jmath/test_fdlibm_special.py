"""Special values behave as Java's StrictMath documents them (signed zeros, ±∞, NaN, subnormals),
and a few exact results taken from spec/fdlibm-vectors.txt."""

from __future__ import annotations

import math
import struct

import pytest

from tbsim.jmath import fdlibm

INF = math.inf
NAN = math.nan
PI = math.pi
MIN_SUB = 5e-324
MAX_SUB = 2.225073858507201e-308
MIN_NORMAL = 2.2250738585072014e-308


def bits(x: float) -> int:
    return struct.unpack(">Q", struct.pack(">d", x))[0]


def same(a: float, b: float) -> bool:
    """Equal bits, or both NaN (the NaN payload is the hardware's)."""
    return bits(a) == bits(b) or (math.isnan(a) and math.isnan(b))


@pytest.mark.parametrize(
    "x, want",
    [(0.0, 0.0), (-0.0, -0.0), (MIN_SUB, MIN_SUB), (-MIN_SUB, -MIN_SUB), (MAX_SUB, MAX_SUB),
     (INF, NAN), (-INF, NAN), (NAN, NAN), (1e-9, 1e-9)],
)
def test_sin_special(x: float, want: float) -> None:
    assert same(fdlibm.sin(x), want)


@pytest.mark.parametrize(
    "x, want", [(0.0, 1.0), (-0.0, 1.0), (MIN_SUB, 1.0), (INF, NAN), (-INF, NAN), (NAN, NAN)]
)
def test_cos_special(x: float, want: float) -> None:
    assert same(fdlibm.cos(x), want)


def test_sin_cos_at_pi_multiples() -> None:
    # vectors: sin(π) = 0x3ca1a62633145c07, cos(π) = -1, sin(2π) = -0x3cb1a62633145c07
    assert bits(fdlibm.sin(PI)) == 0x3CA1A62633145C07
    assert fdlibm.cos(PI) == -1.0
    assert bits(fdlibm.sin(2 * PI)) == 0xBCB1A62633145C07
    assert fdlibm.cos(2 * PI) == 1.0


@pytest.mark.parametrize(
    "y, x, want",
    [
        # signed zeros (Java: atan2(±0, +0) = ±0, atan2(±0, -0) = ±π, atan2(±0, x<0) = ±π)
        (0.0, 0.0, 0.0), (-0.0, 0.0, -0.0), (0.0, -0.0, PI), (-0.0, -0.0, -PI),
        (0.0, 3.0, 0.0), (-0.0, 3.0, -0.0), (0.0, -3.0, PI), (-0.0, -3.0, -PI),
        (2.0, 0.0, PI / 2), (2.0, -0.0, PI / 2), (-2.0, 0.0, -PI / 2), (-2.0, -0.0, -PI / 2),
        # infinities
        (INF, INF, PI / 4), (-INF, INF, -PI / 4), (INF, -INF, 3 * PI / 4), (-INF, -INF, -3 * PI / 4),
        (1.0, INF, 0.0), (-1.0, INF, -0.0), (1.0, -INF, PI), (-1.0, -INF, -PI),
        (INF, 1.0, PI / 2), (-INF, 1.0, -PI / 2), (INF, -1.0, PI / 2), (-INF, -1.0, -PI / 2),
        # NaN in either place
        (NAN, 1.0, NAN), (1.0, NAN, NAN), (NAN, NAN, NAN), (0.0, NAN, NAN), (INF, NAN, NAN),
        # x = 1 goes through atan(y)
        (0.0, 1.0, 0.0), (-0.0, 1.0, -0.0), (1.0, 1.0, PI / 4), (INF, 1.0, PI / 2),
        # huge and tiny ratios: |y/x| > 2^60 gives ±π/2; tiny ratio with x < 0 gives ±π
        (1e300, 1e-300, PI / 2), (-1e300, 1e-300, -PI / 2), (1e-300, -1e300, PI), (-1e-300, -1e300, -PI),
        (1e-300, 1e300, 0.0), (-1e-300, 1e300, -0.0),
        # subnormals
        (MIN_SUB, MIN_SUB, PI / 4), (MIN_SUB, -MIN_SUB, 3 * PI / 4), (-MIN_SUB, 1.0, -MIN_SUB),
    ],
)
def test_atan2_special(y: float, x: float, want: float) -> None:
    assert same(fdlibm.atan2(y, x), want), (y, x, fdlibm.atan2(y, x), want)


def test_atan2_1e_minus_300_over_1e300_underflows_to_signed_zero() -> None:
    assert bits(fdlibm.atan2(1e-300, 1e300)) == 0
    assert bits(fdlibm.atan2(-1e-300, 1e300)) == 0x8000000000000000


@pytest.mark.parametrize(
    "x, want",
    [(1.0, 0.0), (-1.0, PI), (0.0, PI / 2), (-0.0, PI / 2), (MIN_SUB, PI / 2), (0.5, 1.0471975511965979),
     (-0.5, 2.0943951023931957), (1.0000000000000002, NAN), (-1.0000000000000002, NAN), (2.0, NAN),
     (INF, NAN), (-INF, NAN), (NAN, NAN)],
)
def test_acos_special(x: float, want: float) -> None:
    assert same(fdlibm.acos(x), want), (x, fdlibm.acos(x), want)


def test_acos_of_one_is_positive_zero() -> None:
    assert bits(fdlibm.acos(1.0)) == 0


@pytest.mark.parametrize(
    "x, want",
    [(1.0, 0.0), (0.0, -INF), (-0.0, -INF), (INF, INF), (-INF, NAN), (-1.0, NAN), (-MIN_SUB, NAN),
     (NAN, NAN), (2.0, 0.6931471805599453), (math.e, 1.0)],
)
def test_log_special(x: float, want: float) -> None:
    assert same(fdlibm.log(x), want), (x, fdlibm.log(x), want)


def test_log_subnormal_and_near_one_bits() -> None:
    # from the vectors: log(2^-1074), log(1 - 2^-53), log(1 + 2^-52), log(0.5)
    assert bits(fdlibm.log(MIN_SUB)) == 0xC0874385446D71C3
    assert bits(fdlibm.log(0.9999999999999999)) == 0xBCA0000000000000
    assert bits(fdlibm.log(1.0000000000000002)) == 0x3CAFFFFFFFFFFFFF
    assert bits(fdlibm.log(0.5)) == 0xBFE62E42FEFA39EF
    assert bits(fdlibm.log(1.0)) == 0


def test_results_are_python_floats() -> None:
    for f in (fdlibm.sin, fdlibm.cos, fdlibm.acos, fdlibm.log):
        assert type(f(0.25)) is float
    assert type(fdlibm.atan2(0.25, -0.5)) is float


def test_exact_mode_binds_these_functions() -> None:
    from tbsim import jmath

    before = jmath.mode()
    try:
        jmath.use("exact")
        assert (jmath.sin, jmath.cos, jmath.atan2, jmath.acos, jmath.log) == (
            fdlibm.sin, fdlibm.cos, fdlibm.atan2, fdlibm.acos, fdlibm.log)
    finally:
        jmath.use(before)
