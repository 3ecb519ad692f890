"""TeamBots' Polygon2 tests as tbsim computes them, on facts read from the original's source."""

from __future__ import annotations

import math

from tbsim.geometry.polygon2 import (
    disc_hits_polygon,
    java_div,
    point_within,
    polygons_cross,
    segment_crosses,
)

SQUARE = [[1.0, 1.0], [1.0, -1.0], [-1.0, -1.0], [-1.0, 1.0]]  # clockwise, as Polygon2 assumes


def test_point_within_is_never_left_of_a_clockwise_edge() -> None:
    assert point_within(SQUARE, 0.0, 0.0)
    assert point_within(SQUARE, 1.0, 0.0)  # on an edge counts as inside
    assert not point_within(SQUARE, 1.5, 0.0)


def test_crossings_count_only_inside_both_segments_by_more_than_half_a_percent() -> None:
    assert segment_crosses(SQUARE, 0.0, 0.0, 2.0, 0.0)
    assert not segment_crosses(SQUARE, 0.999, 0.0, 3.0, 0.0)  # meets the edge at s < 0.005
    assert not segment_crosses(SQUARE, 2.0, 2.0, 3.0, 3.0)
    assert polygons_cross(SQUARE, [[0.0, 0.0], [2.0, 0.5], [2.0, -0.5]])
    assert not polygons_cross(SQUARE, [[0.0, 0.0], [0.5, 0.1], [0.5, -0.1]])  # inside, no edge crosses


def test_a_disc_hitting_a_vertex_leaves_that_edge_moved_by_minus_its_centre() -> None:
    """The original subtracts the disc's centre from both vertices of an edge and returns true
    before adding it back when either is within the radius."""
    verts = [list(v) for v in SQUARE]
    assert disc_hits_polygon(verts, 1.1, 1.1, 0.2)
    assert verts[0] == [1.0 - 1.1, 1.0 - 1.1] and verts[1] == [1.0 - 1.1, -1.0 - 1.1]
    assert verts[2:] == SQUARE[2:]


def test_a_missing_disc_leaves_each_vertex_rounded_by_a_round_trip() -> None:
    verts = [[0.1, 0.3], [0.3, -0.7], [-0.7, -0.9]]
    assert not disc_hits_polygon(verts, 5.3, -7.7, 0.1)
    # every vertex went through (v − c) + c twice (as the end of one edge, the start of the next)
    for v, (x, y) in zip(verts, [[0.1, 0.3], [0.3, -0.7], [-0.7, -0.9]]):
        for _ in range(2):
            x = (x - 5.3) + 5.3
            y = (y - -7.7) + -7.7
        assert v == [x, y]
    assert verts[0] != [0.1, 0.3]  # the rounding is real


def test_a_disc_touching_an_edge_between_its_ends() -> None:
    assert disc_hits_polygon([list(v) for v in SQUARE], 1.15, 0.0, 0.2)
    assert not disc_hits_polygon([list(v) for v in SQUARE], 1.25, 0.0, 0.2)


def test_java_division_by_zero() -> None:
    assert java_div(1.0, 0.0) == math.inf and java_div(-1.0, 0.0) == -math.inf
    assert java_div(1.0, -0.0) == -math.inf
    assert math.isnan(java_div(0.0, 0.0))
