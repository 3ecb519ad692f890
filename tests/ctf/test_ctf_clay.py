"""The CTF teams' own Clay nodes: v_Avoid_v and d_ForageReward_bbbb (Clay's documented rules)."""

from __future__ import annotations

from tbsim.controllers.clay.ctf import v_Avoid_v
from tbsim.controllers.clay.node import BooleanNode, VectorNode
from tbsim.controllers.ctf.reward import d_ForageReward_bbbb
from tbsim.geometry.units import HUGE
from tbsim.geometry.vec2 import Vec2


class Point(VectorNode):
    def __init__(self, x: float, y: float) -> None:
        self.x, self.y = x, y

    def value(self, t: int) -> Vec2:
        return Vec2(self.x, self.y)


class Flags(BooleanNode):
    """A boolean child that replays a list of values, one per fresh evaluation."""

    def __init__(self, values: list[bool]) -> None:
        self.values = list(values)

    def value(self, t: int) -> bool:
        return self.values.pop(0)


def test_avoid_points_away_linearly_inside_the_sphere():
    v = v_Avoid_v(2.0, 0.5, Point(1.25, 0.0)).value(100)
    # magnitude −(2 − 1.25)/(2 − 0.5) = −0.5: half a unit, pointing away (−x)
    assert (v.x, v.r) == (-0.5, 0.5)


def test_avoid_is_huge_inside_the_safety_zone_and_zero_beyond_the_sphere():
    assert v_Avoid_v(2.0, 0.5, Point(0.0, 0.25)).value(100).r == HUGE
    assert v_Avoid_v(2.0, 0.5, Point(0.0, 3.0)).value(100).r == 0.0


def test_avoid_keeps_the_defaults_on_illegal_parameters():
    node = v_Avoid_v(0.5, 2.0, Point(0.5, 0.0))  # sphere < safety: sphere 1, safety 0
    assert (node.sphere, node.safety) == (1.0, 0.0)
    assert node.value(100).x == -0.5


def test_avoid_is_stale_at_time_zero():
    assert (v_Avoid_v(2.0, 0.5, Point(1.0, 0.0)).value(0).x) == 1.0  # Vec2(): unit East


def test_reward_when_a_held_object_is_let_go_near_its_bin():
    # (close to red bin, holding red, close to blue bin, holding blue), evaluated at t = 1, 2, 3
    reward = d_ForageReward_bbbb(Flags([False, True, True]), Flags([True, True, False]),
                                 Flags([False, False, False]), Flags([False, False, False]))
    assert [reward.value(t) for t in (1, 2, 3)] == [-1.0, -1.0, 1.0]
    assert reward.value(3) == 1.0  # cached for the same time stamp


def test_no_reward_for_a_drop_far_from_the_bin_and_none_at_time_zero():
    reward = d_ForageReward_bbbb(Flags([False, False]), Flags([True, False]),
                                 Flags([False, False]), Flags([False, False]))
    assert reward.value(0) == -1.0  # stale at t = 0: nothing evaluated
    assert [reward.value(t) for t in (1, 2)] == [-1.0, -1.0]


def test_a_blue_delivery_counts_even_after_red_said_no():
    reward = d_ForageReward_bbbb(Flags([False, False]), Flags([False, False]),
                                 Flags([True, True]), Flags([True, False]))
    assert [reward.value(t) for t in (1, 2)] == [-1.0, 1.0]
