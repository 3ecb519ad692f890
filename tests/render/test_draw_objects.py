"""What each SoccerBots object draws, checked through a RecordingCanvas (spec §3.7, §5.8, §5.10)."""

from __future__ import annotations

from math import atan2, cos, hypot, pi, sin

import pytest

from tbsim.objects.obstacle import ObstacleInvisibleSim, ObstacleSim
from tbsim.render.canvas import RecordingCanvas
from tbsim.soccer.ball import GolfBallNoiseSim
from tbsim.soccer.field import SocFieldSmallSim
from tbsim.soccer.robot import RADIUS, SocSmallSim

STOCK_BOUNDS = (-1.47, 1.47, -0.8625, 0.8625)
PX = 2.94 / 800  # metres per pixel of an 800-pixel-wide stock view
WHITE = 0xFFFFFF


def canvas() -> RecordingCanvas:
    return RecordingCanvas(STOCK_BOUNDS, PX)


def of_kind(c: RecordingCanvas, kind: str) -> list[tuple]:
    return [call for call in c.calls if call[0] == kind]


def make_robot(x: float, fg: int = 0xEAEA00, bg: int = 0xFFFFFF, id: int = 6) -> SocSmallSim:
    r = SocSmallSim()
    r.init(x, 0.0, 0.0, 0.0, fg, bg, 1, id, 7)
    return r


# -- the field ---------------------------------------------------------------------------------
def test_field_outer_boundary_is_four_pixels_of_white_from_1_39_by_0_7825_inwards():
    f = SocFieldSmallSim()
    f.init(0, 0, 0, 0, 0x009000, 0x000000, 0, 0, 0)
    c = canvas()
    f.draw(c)
    outer = [call for call in of_kind(c, "rect") if call[6] == WHITE and call[5] is None][:4]
    assert outer[0][1:5] == pytest.approx((-1.39, -0.7825, 1.39, 0.7825))
    for k, call in enumerate(outer):
        assert call[1:5] == pytest.approx((-1.39 + k * PX, -0.7825 + k * PX, 1.39 - k * PX, 0.7825 - k * PX))


def test_field_centre_line_circle_defence_zones_and_goals():
    f = SocFieldSmallSim()
    f.init(0, 0, 0, 0, 0x009000, 0x000000, 0, 0, 0)
    c = canvas()
    f.draw(c)
    lines = of_kind(c, "line")
    assert ("line", 0.0, -0.7825, 0.0, 0.7825, WHITE, 2.0) in lines
    circles = of_kind(c, "circle")
    assert circles[0][1:6] == (0.0, 0.0, 0.15, None, WHITE)  # centre circle, radius 0.15
    rects = of_kind(c, "rect")
    # defence zones: 0.225 deep from the outer line, 1.0 wide
    assert any(r[1:5] == pytest.approx((-1.39, -0.5, -1.39 + 0.225, 0.5)) for r in rects)
    assert any(r[1:5] == pytest.approx((1.39, -0.5, 1.39 - 0.225, 0.5)) for r in rects)
    # goals: filled blue, 0.1 deep, 0.5 wide (|y| < 0.25), outside the field
    goals = [r for r in rects if r[5] == 0x0000FF]
    assert len(goals) == 2
    for g in goals:
        assert (g[2], g[4]) == (-0.25, 0.25)
        assert abs(abs(g[1] - g[3]) - 0.1) < 1e-12
        assert min(abs(g[1]), abs(g[3])) < 1.39 < max(abs(g[1]), abs(g[3]))
    # four corner marks (two strokes each) between (±1.37, ±0.7325) and (±1.34, ±0.7625)
    corner = [ln for ln in lines if abs(ln[1]) == 1.37]
    assert len(corner) == 8
    quadrants = {(ln[1] > 0, ln[2] > 0) for ln in corner}
    assert quadrants == {(True, True), (True, False), (False, True), (False, False)}


def test_field_is_not_filled_so_the_background_shows():
    f = SocFieldSmallSim()
    f.init(0, 0, 0, 0, 0x123456, 0x000000, 0, 0, 0)
    c = canvas()
    f.draw(c)
    fills = {call[5] for call in of_kind(c, "rect")} | {call[4] for call in of_kind(c, "circle")}
    assert 0x123456 not in fills


# -- robots ------------------------------------------------------------------------------------
@pytest.mark.parametrize("heading", [0.0, 1.0, -2.5, pi])
def test_robot_is_a_disc_in_quarters_starting_at_its_heading(heading):
    r = make_robot(-0.5)
    r.st = heading  # the drawn heading is the steering angle
    c = canvas()
    r.draw(c)
    quarters = of_kind(c, "polygon")
    assert [q[2] for q in quarters] == [0xEAEA00, 0xFFFFFF, 0xEAEA00, 0xFFFFFF]
    assert all(q[3] is None for q in quarters)
    for k, q in enumerate(quarters):
        centre, first, *_, last = q[1]
        assert centre == (r.x, r.y)
        a0 = atan2(first[1] - r.y, first[0] - r.x)
        a1 = atan2(last[1] - r.y, last[0] - r.x)
        assert cos(a0 - (heading + k * pi / 2)) == pytest.approx(1.0)
        assert cos(a1 - (heading + (k + 1) * pi / 2)) == pytest.approx(1.0)
        for x, y in q[1][1:]:
            assert hypot(x - r.x, y - r.y) == pytest.approx(RADIUS)


def test_robot_heading_is_a_black_line_from_the_centre_to_the_rim():
    r = make_robot(0.5, fg=0xFF0000, bg=0x0000FF)
    r.st = 0.7
    c = canvas()
    r.draw(c)
    (line,) = of_kind(c, "line")
    _, x1, y1, x2, y2, colour, _ = line
    assert (x1, y1) == (r.x, r.y)
    assert (x2, y2) == pytest.approx((r.x + RADIUS * cos(0.7), r.y + RADIUS * sin(0.7)))
    assert colour == 0x000000


def test_robot_state_text_is_its_display_string():
    r = make_robot(0.5)
    assert r.state_text() == "blank"  # TeamBots' default display string
    r.set_display_string("get behind ball")
    assert r.state_text() == "get behind ball"


# -- the ball ----------------------------------------------------------------------------------
def test_ball_is_a_filled_disc_with_the_score_line_in_white_above_the_field():
    b = GolfBallNoiseSim()
    b.init(0.3, -0.2, 0, 0.02, 0xF0B000, 0x000000, 3, 5, 8)
    b.west_score, b.east_score, b.shotclock = 2, 1, 41.7
    c = canvas()
    b.draw(c)
    assert of_kind(c, "circle") == [("circle", 0.3, -0.2, 0.02, 0xF0B000, None)]
    (text,) = of_kind(c, "text")
    assert text[3] == "score: 2:1 shot: 41"  # spec §5.8: S is the shot clock truncated
    assert text[4] == WHITE
    assert text[1] == -1.39 and text[2] > 0.7825  # above the field's top-left corner


# -- obstacles ---------------------------------------------------------------------------------
def test_obstacle_draws_a_disc_and_the_invisible_one_nothing():
    o = ObstacleSim()
    o.init(1.0, 2.0, 0, 0.3, 0x808080, 0x000000, 0, 0, 0)
    c = canvas()
    o.draw(c)
    assert c.calls == [("circle", 1.0, 2.0, 0.3, 0x808080, 0x000000)]
    inv = ObstacleInvisibleSim()
    inv.init(2.047, 1.4396, 0, 1.0, 0, 0, 0, 1, 0)
    c = canvas()
    inv.draw(c)
    assert c.calls == []


def test_drawing_changes_nothing_the_physics_reads():
    r = make_robot(-0.5)
    b = GolfBallNoiseSim()
    b.init(0.0, 0.0, 0, 0.02, 0xF0B000, 0x000000, 3, 5, 8)
    before = (dict(vars(r)), dict(vars(b)))
    r.draw(canvas())
    b.draw(canvas())
    assert (dict(vars(r)), dict(vars(b))) == before
