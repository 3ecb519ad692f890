"""``tbsim.jrandom.JavaRandom`` reproduces java.util.Random (spec §9).

Table values and sequences are the spec's §9 vectors; the rest (marked) were produced by
java.util.Random on OpenJDK 17.
"""

from __future__ import annotations

import math
import struct

import pytest

from tbsim.jrandom import JavaRandom


@pytest.mark.parametrize(
    "seed, first_int, d1, d2, gauss",
    [
        (0, -1155484576, 0.730967787376657, 0.24053641567148587, 0.8025330637390305),
        (42, -1170105035, 0.7275636800328681, 0.6832234717598454, 1.1419053154730547),
        (-1, 1155099827, 0.26894263088050496, 0.012269981921235296, 1.7853314409882288),
        (8, -1158562568, 0.7302511331990172, 0.5968915822372118, 1.535612196870151),
    ],
)
def test_spec_table_for_fresh_generators(seed: int, first_int: int, d1: float, d2: float, gauss: float) -> None:
    assert JavaRandom(seed).next_int() == first_int
    r = JavaRandom(seed)
    assert r.next_double() == d1
    assert r.next_double() == d2
    assert JavaRandom(seed).next_gaussian() == gauss


def test_seed_0_two_gaussians() -> None:
    r = JavaRandom(0)
    assert r.next_gaussian() == 0.8025330637390305
    assert r.next_gaussian() == -0.9015460884175122


def test_seed_0_mixed_sequence() -> None:
    r = JavaRandom(0)
    assert r.next_int(100) == 60
    assert r.next_int(16) == 13
    assert r.next_long() == 4437113781045784766
    f = r.next_float()
    assert f == struct.unpack("<f", struct.pack("<f", 0.6374174))[0]  # the single-precision value
    assert r.next_boolean() is False


def test_stock_ball_noise_seed_8() -> None:
    r = JavaRandom(8)
    assert [r.next_double() for _ in range(5)] == [
        0.7302511331990172, 0.5968915822372118, 0.1997967977304621, 0.8086773224456854, 0.559230256306747,
    ]


def test_next_int_rejection_loop_matches_java() -> None:
    # OpenJDK 17: new Random(0).nextInt(2^30 + 1), eight times (rejects about half the draws)
    r = JavaRandom(0)
    assert [r.next_int(1073741825) for _ in range(8)] == [
        516548029, 663681053, 251269761, 715581077, 542832677, 827187473, 49567875, 377907320,
    ]


def test_next_int_small_and_power_of_two_bounds_match_java() -> None:
    # OpenJDK 17: new Random(12345): nextInt(7) x5, nextInt(2^30) x3, nextInt(1)
    r = JavaRandom(12345)
    got = [r.next_int(7) for _ in range(5)] + [r.next_int(1 << 30) for _ in range(3)] + [r.next_int(1)]
    assert got == [5, 2, 4, 6, 2, 40451042, 350550687, 133861401, 0]


@pytest.mark.parametrize("bound", [0, -1])
def test_next_int_rejects_non_positive_bound(bound: int) -> None:
    with pytest.raises(ValueError):
        JavaRandom(1).next_int(bound)


def test_seed_is_signed_64_bit_and_only_low_48_bits_matter() -> None:
    # OpenJDK 17: new Random(Long.MIN_VALUE) -> nextLong x2, nextFloat, nextGaussian x3
    r = JavaRandom(-(1 << 63))
    assert r.next_long() == -4962768465676381896
    assert r.next_long() == 4437113781045784766
    assert r.next_float() == struct.unpack("<f", struct.pack("<f", 0.6374174))[0]
    assert [r.next_gaussian() for _ in range(3)] == [-0.35199821740360626, -0.7060140986343248, 0.8072664542310933]
    assert JavaRandom(1 << 48).next_int() == JavaRandom(0).next_int()


def test_set_seed_clears_the_stored_gaussian() -> None:
    r = JavaRandom(8)
    r.next_gaussian()
    r.set_seed(8)
    assert r.next_gaussian() == 1.535612196870151


def test_next_bits_signedness() -> None:
    r = JavaRandom(0)
    assert r.next(32) == -1155484576
    r = JavaRandom(0)
    assert r.next(31) == (-1155484576 & 0xFFFFFFFF) >> 1
    assert all(0 <= JavaRandom(s).next(1) <= 1 for s in range(20))


def test_many_gaussians_match_java_checksum() -> None:
    # OpenJDK 17: new Random(3); sum of (doubleToRawLongBits(nextGaussian()) % 1000003) over 100000
    # calls, with Java's truncating %. Exercises fdlibm log on 100000 arguments in (0, 1).
    r = JavaRandom(3)
    total = 0
    for _ in range(100000):
        b = struct.unpack("<q", struct.pack("<d", r.next_gaussian()))[0]
        total += int(math.copysign(abs(b) % 1000003, b))
    assert total == -157634435


def test_unseeded_generators_differ() -> None:
    assert JavaRandom().next_long() != JavaRandom().next_long()


def test_next_double_fast_form_equals_two_next_calls() -> None:
    for seed in (0, 1, -7, 8, 2**47 + 3, -(2**63)):
        fast, slow = JavaRandom(seed), JavaRandom(seed)
        for _ in range(200):
            want = ((slow.next(26) << 27) + slow.next(27)) * 2.0**-53
            assert fast.next_double() == want
