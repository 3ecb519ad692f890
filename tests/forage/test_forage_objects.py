"""Forage objects (forage spec §2): categories, closest points, quirks, squiggle balls."""

from __future__ import annotations

import logging
import math

import pytest

from tbsim.objects.attractor import AttractorFlagSim, AttractorSim
from tbsim.objects.bin import BinSim
from tbsim.objects.linear import LinearObstacleSim, LineSim
from tbsim.objects.obstacle import ObstacleSim
from tbsim.objects.polygon import PolygonObstacleSim
from tbsim.objects.squiggle import SquiggleBallSim
from tbsim.objects.terrain import (
    HighwaySim,
    ImpassableTerrainSim,
    RoadSim,
    SlowTerrainSim,
    TerrainSim,
)
from tbsim.render.canvas import RecordingCanvas

from forage_kit import make_world, physics_step


def _obj(cls, x=0.0, y=0.0, theta=0.0, r=0.1, vc=0, seed=0):
    o = cls()
    o.init(x, y, theta, r, 0, 0, vc, 0, seed)
    return o


def _line(cls, x1, y1, x2, y2, r=0.1):
    o = cls()
    o.init_linear(x1, y1, x2, y2, r, 0, 0, 2, 0, 0)
    return o


def test_categories():
    cases = [
        (AttractorSim, False, True, True),
        (AttractorFlagSim, False, True, True),
        (SquiggleBallSim, False, True, True),
        (BinSim, False, False, False),
        (PolygonObstacleSim, True, False, False),
        (LinearObstacleSim, True, False, False),
        (LineSim, True, False, False),
        (TerrainSim, False, False, False),
    ]
    for cls, obstacle, pushable, pickupable in cases:
        o = cls()
        assert (o.is_obstacle, o.is_pushable, o.is_pickupable) == (obstacle, pushable, pickupable), cls
    assert [c.traversability for c in (TerrainSim, RoadSim, HighwaySim, SlowTerrainSim,
                                        ImpassableTerrainSim)] == [1.0, 1.5, 2.0, 0.5, 0.0]


def test_attractor_defaults_and_centre_rule():
    a = AttractorSim()
    assert (a.radius, a.vision_class, a.id, a.picked_up, a.deposited) == (0.1, 0, 0, False, False)
    assert (a.left, a.right, a.bottom, a.top) == (-10.0, 10.0, -10.0, 10.0)
    a = _obj(AttractorSim, 1.0, 0.0, r=0.5)
    assert a.closest_point(0, 0).r == 1.0  # the radius is ignored
    assert a.closest_dist(0, 0) == 1.0


def test_polygon_closest_points():
    """Verified: r = 1 at the origin gives (0.5, ≈0) from (0.5, 0.1), (−2, ≈0) from (3, 0), (0, 0)
    from the centre."""
    p = _obj(PolygonObstacleSim, r=1.0)
    v = p.closest_point(0.5, 0.1)
    assert (v.x, v.y) == pytest.approx((0.5, 0.0), abs=1e-12)
    v = p.closest_point(3.0, 0.0)
    assert (v.x, v.y) == pytest.approx((-2.0, 0.0), abs=1e-12)
    v = p.closest_point(0.0, 0.0)
    assert (v.x, v.y, v.r) == (0.0, 0.0, 0.0)
    assert p.closest_dist(3.0, 0.0) == p.closest_point(3.0, 0.0).r


def test_polygon_rotation():
    p = _obj(PolygonObstacleSim, 7.0, -1.0, theta=math.pi / 4, r=1.0)
    xs = sorted(round(x, 9) for x, _ in p.vertices)
    assert xs == pytest.approx([7 - math.sqrt(2), 7.0, 7.0, 7 + math.sqrt(2)])


def test_linear_unit_dx_quirk():
    """Verified: (0,0)–(1,1), r 0.1, is treated as the vertical line x = 0."""
    w = _line(LinearObstacleSim, 0, 0, 1, 1, 0.1)
    v = w.closest_point(0.5, 0.5)
    assert (v.x, v.y) == pytest.approx((-0.4, 0.0), abs=1e-12)


def test_linear_horizontal_vertical_and_slanted():
    h = _line(LinearObstacleSim, -4, 1, 5, 1, 0.2)
    assert h.closest_dist(0.0, 0.0) == pytest.approx(0.8)
    assert (h.get_center(9.0, 1.0).x, h.get_center(9.0, 1.0).y) == (-4.0, 0.0)  # clamped to the end
    v = _line(LinearObstacleSim, 2, -1, 2, 1, 0.1)
    assert v.m == math.inf
    c = v.get_center(0.0, 0.5)
    assert (c.x, c.y) == (2.0, 0.0)
    s = _line(LinearObstacleSim, 0, 0, 2, 2, 0.0)  # x extent 2: a real slope
    c = s.get_center(2.0, 0.0)
    assert (c.x, c.y) == pytest.approx((-1.0, 1.0))
    inside = h.closest_point(0.0, 0.9)
    assert inside.r == 0.0


def test_linear_loaded_with_object_warns_and_is_horizontal(caplog):
    w = LinearObstacleSim()
    with caplog.at_level(logging.WARNING, logger="tbsim.objects"):
        w.init(1.0, 2.0, 0.0, 3.0, 0, 0, 2, 0, 0)
    assert "LinearObstacleSim: initialized with wrong arguments." in caplog.text
    assert (w.sx, w.sy, w.ex, w.ey) == (1.0, 2.0, 4.0, 2.0)
    t = RoadSim()
    with caplog.at_level(logging.WARNING, logger="tbsim.objects"):
        t.init(0.0, 0.0, 0.0, 1.0, 0, 0, 2, 0, 0)
    assert "RoadSim: initialized with wrong arguments." in caplog.text


def test_terrain_closest_point_and_midpoint_centre():
    t = _line(RoadSim, -10, 0, 10, 0, 1.0)
    assert t.closest_dist(3.0, 0.5) == 0.0
    assert t.closest_dist(3.0, 3.0) == pytest.approx(2.0)
    c = t.get_center(3.0, 3.0)
    assert (c.x, c.y) == (-3.0, -3.0)


def test_line_sim_helpers_and_quirk():
    line = _line(LineSim, 0, 0, 2, 1, 0.1)
    assert line.evaluate(2.0) == pytest.approx(1.0)
    assert line.point_on_line(type(line.get_start())(100.0, -100.0))  # "essentially always"
    assert (line.get_end().x, line.get_end().y) == (2.0, 1.0)
    assert line.is_obstacle


def test_squiggle_ball_is_reproducible_from_its_seed_and_stops_when_held():
    def run(seed):
        w = make_world([(SquiggleBallSim, (0.0, 0.0, 0.0, 0.0762, 0))], seed=seed)
        ball = w.objects[0]
        for _ in range(120):
            physics_step(w)
        return ball.x, ball.y

    assert run(3) == run(3)
    assert run(3) != run(4)
    w = make_world([(SquiggleBallSim, (0.0, 0.0, 0.0, 0.0762, 0))])
    ball = w.objects[0]
    assert ball.velocity.r == pytest.approx(0.61)
    physics_step(w)
    assert math.hypot(ball.x, ball.y) == pytest.approx(0.061)
    ball.pick_up(None)
    before = (ball.x, ball.y)
    physics_step(w)
    assert (ball.x, ball.y) == before


def test_squiggle_ball_is_blocked_only_with_its_centre_inside_an_obstacle():
    w = make_world([(SquiggleBallSim, (0.0, 0.0, 0.0, 0.0762, 0)),
                    (ObstacleSim, (0.0, 0.0, 0.0, 0.5, 2))])
    ball = w.objects[0]
    for _ in range(10):
        physics_step(w)
    assert (ball.x, ball.y) == (0.0, 0.0)


def test_drawing_calls():
    canvas = RecordingCanvas()
    for o in (_obj(AttractorSim), _obj(AttractorFlagSim), _obj(BinSim, r=0.5),
              _obj(PolygonObstacleSim, r=1.0), _line(LinearObstacleSim, 0, 0, 3, 0),
              _line(RoadSim, 0, 0, 3, 0)):
        o.draw(canvas)
    kinds = [c[0] for c in canvas.calls]
    assert kinds.count("rect") == 2 + 3 and "polygon" in kinds and "circle" in kinds
    held = _obj(AttractorSim)
    held.pick_up(None)
    canvas = RecordingCanvas()
    held.draw(canvas)
    assert canvas.calls == []
