"""The bounded angle normalisers give the bits of TeamBots' loops (issue 18).

TeamBots normalises with ``while a >= 2π: a -= 2π`` (and the like), which rounds at every pass:
for a huge angle it runs for ever (|a| >= 2**56, where a - 2π == a) or for 10**14 passes. tbsim
reduces large angles binade by binade (units.reduce_loop); these tests hold the result to the
loop itself on many values, including every binade edge and the binade [64, 128) where
subtracting 2π is a rounding tie.
"""

from __future__ import annotations

import math
import random

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from tbsim.geometry.units import (
    PI2, AngleError, best_turn_rad, clip_deg, clip_heading, clip_rad, reduce_loop,
)
from tbsim.geometry.vec2 import Vec2


def loop_clip_rad(a: float) -> float:
    while a >= PI2:
        a -= PI2
    while a < 0.0:
        a += PI2
    return a


def loop_clip_deg(d: float) -> float:
    while d >= 360.0:
        d -= 360.0
    while d < 0.0:
        d += 360.0
    return d


def loop_sett(t: float) -> float:
    while t > PI2:
        t -= PI2
    while t < 0.0:
        t += PI2
    return t


def _values() -> list[float]:
    rng = random.Random(18)
    out = [rng.uniform(-3e3, 3e3) for _ in range(3000)]
    out += [rng.uniform(64.0, 128.0) for _ in range(1000)]  # the tie binade
    for k in range(3, 15):  # each binade edge, a few ulps either side
        edge = math.ldexp(1.0, k)
        out += [edge + j * math.ulp(edge) for j in range(-4, 5)]
    out += [k * PI2 + d for k in range(1, 500, 3) for d in (0.0, 1e-12, -1e-12)]
    return out + [-v for v in out]


@pytest.mark.parametrize("chunk", range(4))
def test_clip_rad_equals_the_loop_on_many_values(chunk):
    values = _values()[chunk::4]
    assert [clip_rad(v).hex() for v in values] == [loop_clip_rad(v).hex() for v in values]


def test_sett_best_turn_and_clip_deg_equal_their_loops():
    values = _values()[::3]
    v = Vec2(1.0, 0.0)
    for a in values:
        v.sett(a)
        assert v.t.hex() == loop_sett(a).hex()
        assert best_turn_rad(a, -a).hex() == best_turn_rad(loop_clip_rad(a), loop_clip_rad(-a)).hex()
    degrees = [a * 57.29577951308232 for a in values]
    assert [clip_deg(d).hex() for d in degrees] == [loop_clip_deg(d).hex() for d in degrees]


def test_large_angles_equal_the_loop():
    """Angles up to 2e6 (300,000 passes of the loop each)."""
    rng = random.Random(1818)
    values = [rng.uniform(3e3, 2e6) for _ in range(40)] + [-rng.uniform(3e3, 2e6) for _ in range(40)]
    assert [clip_rad(v).hex() for v in values] == [loop_clip_rad(v).hex() for v in values]


@settings(max_examples=300, derandomize=True, deadline=None)
@given(st.floats(min_value=-3e3, max_value=3e3))
def test_any_moderate_angle_equals_the_loop(a):
    assert clip_rad(a).hex() == loop_clip_rad(a).hex()


@pytest.mark.parametrize("a", [1e17, 2.0**57, -1e300, math.inf, -math.inf, 1.7e308])
def test_angles_whose_loop_never_ends_are_refused(a):
    with pytest.raises(AngleError, match="would never end"):
        clip_rad(a)
    with pytest.raises(AngleError):
        Vec2(1.0, 0.0).sett(a)


@pytest.mark.parametrize("a", [1e15, -1e16, 7e16])
def test_huge_angles_whose_loop_ends_are_reduced_at_once(a):
    r = clip_rad(a)
    assert 0.0 <= r < PI2
    # the loop's path through the last binades is shared: reducing in two stages agrees
    assert r == clip_rad(reduce_loop(a, PI2, 1e6))


def test_nan_passes_clip_rad_but_not_a_requested_heading():
    assert math.isnan(clip_rad(math.nan))
    with pytest.raises(AngleError, match="NaN"):
        clip_heading(math.nan)
