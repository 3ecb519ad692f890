"""TeamBots' Vec2 and Units semantics (spec §6, stock-teams §1) — the bits teams depend on."""

from __future__ import annotations

import math

import pytest

from tbsim import jmath
from tbsim.geometry import HUGE, PI, PI2, Vec2, best_turn_rad, clip_rad


@pytest.fixture(params=["exact", "fast"], autouse=True)
def math_mode(request):
    jmath.use(request.param)
    yield request.param
    jmath.use("exact")


def test_default_vector_is_the_unit_east_vector_not_zero():
    v = Vec2()
    assert (v.x, v.y, v.t, v.r) == (1.0, 0.0, 0.0, 1.0)


def test_constructor_uses_atan2_and_sqrt_of_squares():
    v = Vec2(3.0, 4.0)
    assert v.r == math.sqrt(3.0 * 3.0 + 4.0 * 4.0) == 5.0
    assert v.t == jmath.atan2(4.0, 3.0)
    assert Vec2(0.0, 0.0).t == 0.0
    assert Vec2(-1.0, -0.0).t == -PI  # atan2(-0, x<0) = -π: the range is [-π, π]


def test_zero_length_vector_keeps_its_heading():
    v = Vec2(0.0, 2.0)
    v.sety(0.0)
    assert v.r == 0.0 and v.t == PI / 2
    w = Vec2(1.0, 1.0)
    w.sub(Vec2(1.0, 1.0))
    assert w.r == 0.0 and w.t == jmath.atan2(1.0, 1.0)


def test_setr_rebuilds_from_the_current_heading_and_negative_length_flips_only_t():
    v = Vec2(1.0, 1.0)
    t = v.t
    v.setr(-2.0)
    assert v.r == 2.0
    assert v.x == -2.0 * jmath.cos(t) and v.y == -2.0 * jmath.sin(t)  # x, y not recomputed
    assert v.t == clip_rad(t + PI)
    z = Vec2(-1.0, 0.5)
    z.setr(0.0)
    assert math.copysign(1.0, z.x) == -1.0  # signed zeros: 0 · cos(t) with cos(t) < 0


def test_normalize_sets_the_length_it_is_not_a_unit_vector():
    v = Vec2(3.0, 4.0)
    v.normalize(10.0)
    assert v.r == 10.0 and abs(v.x - 6.0) < 1e-12


def test_sett_normalises_with_loops_and_keeps_exactly_two_pi():
    v = Vec2(2.0, 0.0)
    v.sett(PI2)
    assert v.t == PI2
    v.sett(-PI / 2)
    assert v.t == -PI / 2 + PI2
    v.sett(3 * PI2 + 0.5)
    assert v.t == ((3 * PI2 + 0.5) - PI2 - PI2) - PI2


def test_add_sub_read_only_components_of_the_other_vector():
    a = Vec2(1.0, 2.0)
    b = Vec2.raw(0.5, 0.5, 123.0, 456.0)  # inconsistent t and r are ignored by add/sub
    a.add(b)
    assert (a.x, a.y) == (1.5, 2.5) and a.r == math.sqrt(1.5 * 1.5 + 2.5 * 2.5)
    a.sub(b)
    assert (a.x, a.y) == (1.0, 2.0)


def test_clone_copies_all_four_fields_verbatim():
    v = Vec2.raw(1.0, 2.0, 99.0, 7.0)
    c = v.clone()
    assert (c.x, c.y, c.t, c.r) == (1.0, 2.0, 99.0, 7.0) and c is not v


def test_clip_rad_loops_can_return_exactly_two_pi_and_keep_minus_zero():
    assert clip_rad(-1e-17) == PI2  # -1e-17 + 2π rounds to 2π (seen in real SchemaDemo runs)
    assert math.copysign(1.0, clip_rad(-0.0)) == -1.0
    assert clip_rad(PI2) == 0.0
    assert math.isnan(clip_rad(float("nan")))
    assert clip_rad(7.0) == 7.0 - PI2


def test_best_turn_is_the_signed_smallest_turn():
    assert best_turn_rad(0.1, 0.2) == 0.2 - 0.1
    assert best_turn_rad(0.1, PI2 - 0.1) == (PI2 - 0.1 - 0.1) - PI2
    assert best_turn_rad(-0.1, 0.1) == 0.1 - (-0.1 + PI2) + PI2
    assert abs(best_turn_rad(0.0, PI)) == PI


def test_huge_is_the_single_precision_literal_widened():
    assert HUGE == 100000000376832.0
