"""The forage teams' Clay nodes (forage spec §4): caching classes, memory, noise, FSA."""

from __future__ import annotations

import math

import pytest

from tbsim.controllers.clay import (
    BooleanNode,
    VectorArrayNode,
    VectorNode,
    b_Close_vv,
    b_NonZero_v,
    b_Not_s,
    b_Persist_s,
    b_WatchDog_s,
    d_Select_i,
    i_FSA_ba,
    v_Closest_va,
    v_FixedPoint_,
    v_Noise_,
    v_Swirl_vav,
    va_Add_vav,
    va_FilterOutClose_vva,
    va_Merge_vava,
    va_PersistBlend_va,
)
from tbsim.geometry.vec2 import Vec2
from tbsim.jrandom import JavaRandom


class Points(VectorArrayNode):
    """A list node returning fresh vectors for the points it is given; counts its calls."""

    def __init__(self, *pts):
        self.pts = list(pts)
        self.calls = 0

    def value(self, t):
        self.calls += 1
        return [Vec2(x, y) for x, y in self.pts]


class Flag(BooleanNode):
    def __init__(self, v=False):
        self.v = v
        self.calls = 0

    def value(self, t):
        self.calls += 1
        return self.v


class Const(VectorNode):
    def __init__(self, x, y):
        self.x, self.y = x, y

    def value(self, t):
        return Vec2(self.x, self.y)


def test_c0_is_stale_at_zero_and_c_minus_1_is_fresh():
    pts = Points((1.0, 0.0))
    merged = va_Merge_vava(pts, Points())
    assert merged.value(0) == []  # C0: the initial empty list
    added = va_Add_vav(pts, Const(1.0, 1.0))
    assert [(v.x, v.y) for v in added.value(0)] == [(2.0, 1.0)]  # C−1
    assert [(v.x, v.y) for v in merged.value(100)] == [(1.0, 0.0)]
    n = pts.calls
    merged.value(100)
    assert pts.calls == n  # cached until a later time stamp
    merged.value(-1)
    assert pts.calls == n + 1  # −1 always recomputes


def test_closest_and_nonzero():
    pts = Points((2.0, 0.0), (0.0, 1.0), (0.0, -1.0))
    closest = v_Closest_va(pts)
    assert (closest.value(0).x, closest.value(0).y) == (1.0, 0.0)  # initial (1, 0)
    v = closest.value(100)
    assert (v.x, v.y) == (0.0, 1.0)  # first of the ties
    pts.pts = []
    v = closest.value(200)
    assert v.r == 0.0
    visible = b_NonZero_v(closest)
    assert visible.value(0) is False  # C0: not fresh at 0
    assert visible.value(300) is False
    pts.pts = [(0.5, 0.5)]
    assert visible.value(400) is True
    assert b_Not_s(visible).value(500) is False


def test_filter_out_close_is_strict():
    f = va_FilterOutClose_vva(1.0, v_FixedPoint_(0.0, 0.0), Points((1.0, 0.0), (1.5, 0.0), (0.2, 0.0)))
    assert [v.x for v in f.value(100)] == [1.5]


def test_close_is_strict():
    assert b_Close_vv(0.4, Const(0.3, 0.0), Const(0.0, 0.0)).value(100) is True
    assert b_Close_vv(0.4, Const(0.4, 0.0), Const(0.0, 0.0)).value(100) is False


def test_persist_holds_a_true_for_its_timeout():
    src = Flag(True)
    p = b_Persist_s(4.0, src)
    assert p.timeout == 4000 and p.value(0) is False
    assert p.value(100) is True
    src.v = False
    assert p.value(4100) is True
    assert p.value(4200) is False


def test_watchdog_fires_after_the_trigger_time_for_the_period():
    src = Flag(False)
    w = b_WatchDog_s(60.0, 20, src)
    assert w.value(100) is False  # first touch at 100
    assert w.value(60100) is False
    assert w.value(60200) is True
    assert w.value(80200) is True
    assert w.value(80300) is False  # expired: touched again, disarmed
    src.v = True
    assert w.value(150000) is False


def test_persist_blend_blends_matches_and_forgets():
    pts = Points((1.0, 0.0))
    mem = va_PersistBlend_va(2, 0.3, 0.75, pts)
    assert mem.timeout == 2000
    assert [(v.x, v.y) for v in mem.value(100)] == [(1.0, 0.0)]
    pts.pts = [(1.2, 0.0)]
    (v,) = mem.value(200)
    assert v.x == pytest.approx(0.75 * 1.0 + 0.25 * 1.2)
    pts.pts = [(5.0, 0.0)]
    assert len(mem.value(300)) == 2
    pts.pts = []
    assert len(mem.value(2250)) == 1  # the first slot expired at 2200
    assert mem.value(2400) == []


def _noise_headings(rng_seed, seed):
    n = v_Noise_(5, JavaRandom(rng_seed), seed)
    return [n.value(t).t for t in range(0, 20000, 100)]


def test_noise_is_a_unit_vector_that_turns_only_after_its_timeout():
    n = v_Noise_(5, JavaRandom(1), 7)
    assert n.value(0).r == pytest.approx(1.0)
    assert 0.0 <= n.accum < 5.0
    headings = {round(n.value(t).t, 12) for t in range(100, 5000, 100)}
    assert len(headings) <= 2  # at most one re-aim within 5 s (the initial timer is random)
    assert _noise_headings(1, 7) == _noise_headings(1, 7)
    assert _noise_headings(1, 7) != _noise_headings(1, 8)


def test_swirl_many_length_is_the_largest_single_magnitude():
    obs = Points((1.0, 0.1), (1.0, -0.1), (-1.0, 0.0))  # the last is behind the reference
    s = v_Swirl_vav(2.0, 0.5, obs, Const(1.0, 0.0))
    v = s.value(100)
    assert v.r == pytest.approx((2.0 - math.hypot(1.0, 0.1)) / 1.5)
    empty = v_Swirl_vav(2.0, 0.5, Points(), Const(1.0, 0.0))
    assert empty.value(100).r == 0.0


def test_fsa_moves_at_most_once_and_stops_at_the_first_true_trigger():
    a, b, c = Flag(True), Flag(True), Flag(True)
    fsa = i_FSA_ba()
    fsa.add_edge(0, a, 1)
    fsa.add_edge(0, b, 2)
    fsa.add_edge(1, c, 0)
    assert fsa.value(0) == 1  # fresh at 0
    assert b.calls == 0  # behind the first true edge: never evaluated
    assert fsa.value(0) == 1  # cached for the same time stamp
    assert fsa.value(100) == 0
    assert fsa.value(-1) == 1


def test_dselect_unset_slots_are_zero():
    fsa = i_FSA_ba()
    sel = d_Select_i(fsa)
    sel.values[0] = -1.0
    assert sel.value(0) == 0.0  # C0: the initial 0.0 at t = 0
    assert sel.value(100) == -1.0
    fsa.state = 5
    assert sel.value(200) == 0.0
