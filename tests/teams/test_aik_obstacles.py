"""AIKHomoG's angular obstacle list (stock-teams §7.9): raw comparisons and the list's quirks."""

from __future__ import annotations

from tbsim.controllers.soccer.aik_obstacles import (
    CLEARANCE,
    NEAR,
    WIDE,
    Obstacle,
    compare,
    free_direction,
    list_add,
    merge_into,
    new_obstacle,
    obscures,
)
from tbsim.geometry.vec2 import Vec2


def test_exact_constants():
    assert CLEARANCE == 0.13999999999999999 and NEAR == 0.13999999999999999
    assert WIDE == 1.7278759594743864


def test_obscures_plain_and_wrapping_intervals():
    assert obscures(0.5, 0.1, 0.3)  # left > right: inside
    assert not obscures(0.5, 0.1, 0.6)
    assert obscures(0.1, 0.5, 0.6) and obscures(0.1, 0.5, 0.0)  # left < right: the outside
    assert obscures(0.2, -0.2, 0.0)  # mixed signs, left positive
    assert obscures(-3.0, 3.0, 3.1) and not obscures(-3.0, 3.0, 0.0)  # mixed, left negative
    assert not obscures(0.5, 0.1, 0.5)  # edges are not covered (strict)


def test_compare_and_merge():
    a = Obstacle(0.5, 0.1)
    b = Obstacle(0.4, 0.0)
    assert compare(a, b) == 0
    merge_into(a, b)  # b covers a.right (0.1) but not a.left (0.5)
    assert (a.left, a.right) == (0.5, 0.0)
    left_one = Obstacle(1.5, 1.2)
    right_one = Obstacle(-1.0, -1.3)
    # Java (AIKHomoG.Obstacle.compare, run on TeamBots 2.0e): -1 one way, 1 the other
    assert compare(left_one, right_one) == -1
    assert compare(right_one, left_one) == 1


def test_list_insertion_duplicates_elements_as_the_original():
    """Java's ObstacleList.add on these three (TeamBots 2.0e AIKHomoG, run through a probe that
    prints the list by identity after each add): {second first}, then {second third first first}:
    the shifting insertElementAt duplicates ``first`` and nothing removes the copy."""
    first = Obstacle(-1.0, -1.3)
    second = Obstacle(1.5, 1.2)
    third = Obstacle(0.2, 0.1)
    obstacles = [first]
    assert compare(second, first) == -1
    list_add(obstacles, second)
    # insertion of `first` after itself, then slot 0 overwritten by the new one
    assert [id(o) for o in obstacles] == [id(second), id(first)]
    assert (compare(third, second), compare(third, first)) == (1, -1)
    list_add(obstacles, third)
    assert [id(o) for o in obstacles] == [id(second), id(third), id(first), id(first)]


def test_list_merge_removes_by_identity():
    a = Obstacle(0.5, 0.1)
    b = Obstacle(2.0, 1.5)
    obstacles = [b, a]
    overlapping = Obstacle(0.45, 0.05)
    list_add(obstacles, overlapping)
    # merged into a (the last one); a then carried left and its first occurrence removed
    assert overlapping not in obstacles
    assert a.right == 0.05
    assert obstacles == [b, a] and obstacles[1] is a


def test_near_player_makes_a_wide_obstacle_and_free_direction_takes_an_edge():
    goal = Vec2(1.0, 0.0)
    player = Vec2(0.1, 0.0)  # centre 10 cm ahead, inside the clearance
    o = new_obstacle(goal, player)
    # cross(goal, player) = 0 ≥ 0: edges at p.t ± WIDE, left from the + side. The literals are
    # Java's (AIKHomoG.Obstacle(goal, p, 0.06, 0.06) on TeamBots 2.0e, OpenJDK 17 with fdlibm
    # everywhere), bit for bit
    assert (o.left, o.right) == (WIDE, -WIDE) == (1.7278759594743864, -1.7278759594743864)
    heading, obstacles = free_direction(goal, 0.3, [player], [])
    # the opponent's surface vector becomes its centre (r + 0.06 = 0.16, outside the clearance):
    # Java's obstacle for that centre, and getFreeDirection's choice, its left edge (angle 0.0
    # from the goal direction against 0.7188299996216243 to the right edge)
    assert [(ob.left, ob.right) for ob in obstacles] == [(8.572527594031464e-16, -0.7188299996216244)]
    assert heading == 8.572527594031464e-16


def test_far_player_behind_me_is_ignored():
    heading, obstacles = free_direction(Vec2(1.0, 0.2), 0.3, [Vec2(-0.25, 0.0)], [Vec2(0.0, 2.0)])
    assert obstacles == [] and heading == Vec2(1.0, 0.2).t
