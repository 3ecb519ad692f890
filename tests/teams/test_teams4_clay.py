"""The team directory's two logic nodes, b_And_bb and b_Shorter_vv, cache as TeamBots' do.

Both start with ``lasttime`` 0 and false, so they are stale (false, children untouched) at t = 0;
a later time stamp or −1 recomputes; b_And_bb evaluates both children every time (Java's ``&&``
comes after both ``Value`` calls), and b_Shorter_vv compares ``|r|`` strictly.
"""

from __future__ import annotations

from tbsim.controllers.clay import BooleanNode, VectorNode, b_And_bb, b_Shorter_vv
from tbsim.geometry.vec2 import Vec2


class Flag(BooleanNode):
    def __init__(self, value: bool) -> None:
        self.flag = value
        self.calls: list[int] = []

    def value(self, t: int) -> bool:
        self.calls.append(t)
        return self.flag


class Fixed(VectorNode):
    def __init__(self, x: float, y: float) -> None:
        self.x = x
        self.y = y
        self.calls: list[int] = []

    def value(self, t: int) -> Vec2:
        self.calls.append(t)
        return Vec2(self.x, self.y)


def test_and_is_stale_at_time_zero():
    a, b = Flag(True), Flag(True)
    node = b_And_bb(a, b)
    assert node.value(0) is False
    assert a.calls == [] and b.calls == []


def test_and_evaluates_both_children_and_caches_per_time_stamp():
    a, b = Flag(False), Flag(True)
    node = b_And_bb(a, b)
    assert node.value(50) is False
    assert a.calls == [50] and b.calls == [50]  # no short circuit
    a.flag = True
    assert node.value(50) is False  # cached
    assert node.value(100) is True
    assert node.value(-1) is True and a.calls == [50, 100, -1]


def test_and_minus_one_keeps_the_time_stamp():
    a, b = Flag(True), Flag(True)
    node = b_And_bb(a, b)
    node.value(100)
    node.value(-1)
    node.value(100)
    assert a.calls == [100, -1]  # 100 is still cached after the −1 call
    node.value(150)
    assert a.calls == [100, -1, 150]


def test_shorter_compares_lengths_strictly():
    near, far = Fixed(0.3, 0.4), Fixed(0.0, 0.6)
    assert b_Shorter_vv(near, far).value(50) is True
    assert b_Shorter_vv(far, near).value(50) is False
    same = Fixed(0.0, 0.5)
    assert b_Shorter_vv(near, same).value(50) is False  # 0.5 is not shorter than 0.5


def test_shorter_is_stale_at_time_zero_and_caches():
    near, far = Fixed(0.1, 0.0), Fixed(1.0, 0.0)
    node = b_Shorter_vv(near, far)
    assert node.value(0) is False and near.calls == []
    assert node.value(50) is True and near.calls == [50] and far.calls == [50]
    near.x = 2.0
    assert node.value(50) is True  # cached
    assert node.value(100) is False
