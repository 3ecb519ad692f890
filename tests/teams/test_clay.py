"""Clay nodes against stock-teams §6.2 (caching, evaluation order, setr scaling, aliasing)."""

from __future__ import annotations

import logging
import math

from fakerobot import FakeWorld
from tbsim.controllers.clay import (
    CachedVectorNode,
    b_BehindBall_r,
    i_Merge_ba,
    v_Average_vv,
    v_Avoid_va,
    v_LinearAttraction_v,
    v_Select_vai,
    v_StaticWeightedSum_va,
    v_SweetSpot_r,
    v_Swirl_vv,
)
from tbsim.controllers.clay.node import BooleanNode, IntNode, VectorArrayNode, VectorNode
from tbsim.geometry.units import HUGE
from tbsim.geometry.vec2 import Vec2


class Const(VectorNode):
    """A vector node returning a fresh copy of a fixed vector, logging each evaluation."""

    def __init__(self, x: float, y: float, log: list | None = None, name: str = "") -> None:
        self.v = Vec2(x, y)
        self.log = log if log is not None else []
        self.name = name

    def value(self, t):
        self.log.append(self.name)
        return self.v.clone()


class ConstList(VectorArrayNode):
    def __init__(self, vectors):
        self.vectors = vectors

    def value(self, t):
        return self.vectors


class Flag(BooleanNode):
    def __init__(self, val):
        self.val = val
        self.calls = 0

    def value(self, t):
        self.calls += 1
        return self.val


class Fixed(IntNode):
    def __init__(self, val):
        self.val = val

    def value(self, t):
        return self.val


class Counting(CachedVectorNode):
    def __init__(self):
        super().__init__()
        self.updates = []

    def update(self, t):
        self.updates.append(t)
        self.last = Vec2(3.0, 4.0)


def test_cached_node_is_stale_at_time_zero_and_yields_east_unit_vector():
    node = Counting()
    v = node.value(0)
    assert node.updates == []
    assert (v.x, v.y, v.t, v.r) == (1.0, 0.0, 0.0, 1.0)


def test_cached_node_recomputes_once_per_time_stamp_and_returns_fresh_vectors():
    node = Counting()
    a = node.value(50)
    b = node.value(50)
    assert node.updates == [50]
    assert a is not b and a is not node.last
    assert (a.x, a.y, a.r) == (3.0, 4.0, 5.0)
    node.value(-1)  # −1 always refreshes but does not move the cache's time
    assert node.updates == [50, -1] and node.lasttime == 50
    node.value(100)
    assert node.updates == [50, -1, 100]


def test_cached_node_rebuilds_from_x_y_not_a_copy():
    node = Counting()
    node.value(50)
    node.last = Vec2.raw(0.0, 0.0, 2.0, 0.0)  # zero vector with a kept heading
    node.lasttime = 100
    v = node.value(100)
    assert v.t == 0.0  # atan2(0, 0), the kept heading 2.0 is not carried


def test_average_evaluates_a_then_b_and_halves_through_setr():
    order: list = []
    avg = v_Average_vv(Const(0.3, -0.7, order, "a"), Const(-1.1, 0.25, order, "b"))
    v = avg.value(50)
    assert order == ["a", "b"]
    expected = Vec2(0.3, -0.7)
    expected.add(Vec2(-1.1, 0.25))
    expected.setr(expected.r * 0.5)
    assert (v.x, v.y) == (expected.x, expected.y)


def test_avoid_magnitudes_mutate_the_list_and_sum_is_cut_to_the_largest():
    near = Vec2(0.1, 0.0)  # inside safety 0.16: −HUGE
    mid = Vec2(0.0, 0.5)  # inside the sphere: −(1 − 0.5)/(1 − 0.16)
    far = Vec2(-2.0, 0.0)  # outside: 0
    avoid = v_Avoid_va(1.0, 0.06 + 0.1, ConstList([near, mid, far]))
    v = avoid.value(50)
    assert near.r == HUGE and near.t == math.pi  # flipped away
    assert mid.r == (1.0 - 0.5) / (1.0 - 0.16)
    assert far.r == 0.0
    # the sum is longer than 1, so its length becomes the largest |magnitude|, HUGE
    assert avoid.last.r == HUGE
    assert v.x < 0


def test_avoid_small_sum_is_kept():
    o = Vec2(0.0, 0.9)
    avoid = v_Avoid_va(1.0, 0.16, ConstList([o]))
    v = avoid.value(50)
    m = (-1 * (1.0 - 0.9)) / (1.0 - 0.16)
    assert math.isclose(v.r, -m) and v.y < 0


def test_illegal_parameters_fall_back(caplog):
    with caplog.at_level(logging.WARNING, logger="tbsim.controllers.clay"):
        avoid = v_Avoid_va(0.1, 0.5, ConstList([]))
        attr = v_LinearAttraction_v(0.1, 0.5, Const(1.0, 0.0))
        swirl = v_Swirl_vv(-1.0, 0.0, Const(1.0, 0.0), Const(1.0, 0.0))
    assert (avoid.sphere, avoid.safety) == (1.0, 0.0)
    assert (attr.cz, attr.dz) == (1.0, 0.0)
    assert (swirl.sphere, swirl.safety) == (1.0, 0.0)
    assert "v_Avoid_va: illegal parameters" in caplog.text
    assert "v_LinearAttraction_v: illegal parameters" in caplog.text
    assert "v_Swirl_vv: illegal parameters" in caplog.text


def test_linear_attraction_ramp():
    def mag(r):
        return v_LinearAttraction_v(0.3, 0.2, Const(r, 0.0)).value(50).r

    assert mag(0.1) == 0.0
    assert math.isclose(mag(0.25), 0.5)
    assert mag(0.5) == 1.0
    unit = v_LinearAttraction_v(0.0, 0.0, Const(0.0, -3.0)).value(50)
    assert unit.r == 1.0 and unit.y == -1.0


def test_swirl_turns_the_obstacle_toward_the_reference_side():
    # ball ahead (heading 0), reference counter-clockwise of it (0.3 rad): turn by +π/2
    v = v_Swirl_vv(0.5, 0.0, Const(0.25, 0.0), Const(1.0, 0.3)).value(50)
    assert math.isclose(v.t, math.pi / 2) and math.isclose(v.r, (0.5 - 0.25) / 0.5)
    # reference clockwise of it: turn by −π/2 (sett keeps it in [0, 2π])
    v = v_Swirl_vv(0.5, 0.0, Const(0.25, 0.0), Const(1.0, -0.3)).value(50)
    assert math.isclose(v.t, -math.pi / 2)
    # inside the safety radius the magnitude is 1; beyond the sphere it is 0
    assert v_Swirl_vv(0.5, 0.1, Const(0.05, 0.0), Const(1.0, 0.3)).value(50).r == 1.0
    assert v_Swirl_vv(0.5, 0.1, Const(0.7, 0.0), Const(1.0, 0.3)).value(50).r == 0.0
    # reference more than 90° away from the obstacle: no swirl, a zero vector
    v = v_Swirl_vv(0.5, 0.0, Const(0.25, 0.0), Const(-1.0, 0.1)).value(50)
    assert v.r == 0.0


def test_swirl_evaluates_obstacle_before_reference():
    order: list = []
    v_Swirl_vv(0.5, 0.0, Const(1.0, 0.0, order, "obs"), Const(1.0, 0.0, order, "ref")).value(50)
    assert order == ["obs", "ref"]


def test_weighted_sum_scales_through_setr_and_stops_at_the_first_empty_slot():
    wsum = v_StaticWeightedSum_va()
    wsum.add_term(Const(0.0, 2.0), 0.5)
    wsum.add_term(Const(3.0, 0.0), 1.0)
    wsum.embedded[3] = Const(100.0, 100.0)  # after an empty slot: ignored
    v = wsum.value(50)
    a = Vec2(0.0, 2.0)
    a.setr(a.r * 0.5)
    expected = Vec2(1.0, 0.0)  # Vec2() then setr(0): keeps heading 0
    expected.setr(0)
    expected.add(a)
    expected.add(Vec2(3.0, 0.0))
    assert (v.x, v.y) == (expected.x, expected.y)


def test_select_follows_the_selector_and_keeps_its_value_on_bad_choices(caplog):
    sel = v_Select_vai(Fixed(1))
    sel.embedded[0] = Const(1.0, 0.0)
    sel.embedded[1] = Const(0.0, 1.0)
    assert sel.value(50).y == 1.0
    sel.selector = Fixed(-5)  # |−5| = 5: an empty slot
    with caplog.at_level(logging.WARNING, logger="tbsim.controllers.clay"):
        v = sel.value(100)
    assert v.y == 1.0 and "illegal selection: 5 null" in caplog.text
    sel.selector = Fixed(25)
    with caplog.at_level(logging.WARNING, logger="tbsim.controllers.clay"):
        sel.value(150)
    assert "25 out of range" in caplog.text


def test_merge_packs_booleans_and_is_evaluated_at_time_zero():
    merge = i_Merge_ba()
    flags = [Flag(True), Flag(False), Flag(True)]
    for i, f in enumerate(flags):
        merge.embedded[i] = f
    assert merge.value(0) == 0b101
    assert merge.value(0) == 0b101 and flags[0].calls == 1  # same stamp: cached
    merge.value(50)
    assert flags[0].calls == 2


def _robot(me, ball, east=False):
    world = FakeWorld(ball)
    return world.add(6, me[0], me[1], east)


def test_sweet_spot_returns_its_stored_vector_and_attraction_rescales_it():
    robot = _robot((-0.5, 0.2), (0.1, -0.1))
    spot = v_SweetSpot_r(robot)
    assert spot.value(0).r == 1.0  # stale at t = 0: the initial Vec2()
    s = spot.value(50)
    assert s is spot.value(50) is spot.last
    ball = robot.get_ball(50)
    expected = Vec2(ball.x, ball.y)
    expected.sub(robot.get_opponents_goal(50))
    expected.setr(0.06)
    expected.add(ball)
    assert (s.x, s.y, s.t, s.r) == (expected.x, expected.y, expected.t, expected.r)
    v_LinearAttraction_v(0.0, 0.0, spot).value(50)
    assert s.r == 1.0  # the stored object itself was set to length 1


def test_behind_ball_needs_3cm_in_x_toward_their_goal():
    assert not b_BehindBall_r(_robot((0.0, 0.0), (0.5, 0.0))).value(0)  # stale at t = 0
    assert b_BehindBall_r(_robot((0.0, 0.0), (0.03, 0.4))).value(50)
    assert not b_BehindBall_r(_robot((0.0, 0.0), (0.0299, 0.0))).value(50)
    assert not b_BehindBall_r(_robot((0.0, 0.0), (-0.5, 0.0))).value(50)
    assert b_BehindBall_r(_robot((0.0, 0.0), (-0.5, 0.0), east=True)).value(50)
