"""draw_world: TeamBots' draw order (spec §3.7) and the view_* flags, through a RecordingCanvas."""

from __future__ import annotations

import pytest

from tbsim import dsc
from tbsim.kernel import Kernel
from tbsim.render.canvas import RecordingCanvas
from tbsim.render.scene import (
    TRAIL_LENGTH,
    ViewFlags,
    clock_text,
    draw_world,
    record_trails,
    shown_time,
)

PX = 2.94 / 800


@pytest.fixture
def kernel(small_scene):
    k = Kernel(dsc.load(small_scene(extra="view_robot_state on")))
    k.start_trial()
    return k


def draw(kernel, flags: ViewFlags, sim_time=None) -> RecordingCanvas:
    c = RecordingCanvas(tuple(kernel.scene.settings.bounds), PX)
    draw_world(kernel.world, c, flags, kernel.scene.settings.background, sim_time)
    return c


def texts(c: RecordingCanvas) -> list[tuple]:
    return [call for call in c.calls if call[0] == "text"]


def test_view_flags_come_from_the_directives(kernel):
    assert ViewFlags.from_settings(kernel.scene.settings) == ViewFlags(robot_state=True)


def test_background_first_then_objects_in_file_order(kernel):
    c = draw(kernel, ViewFlags())
    assert c.calls[0] == ("rect", -1.47, -0.8625, 1.47, 0.8625, 0x009000, None)
    # the field's markings come before any robot quarter, and the ball before the robots
    kinds = [call[0] for call in c.calls]
    first_polygon = kinds.index("polygon")
    ball = next(i for i, call in enumerate(c.calls) if call[0] == "circle" and call[4] == 0xF0B000)
    field_goal = max(i for i, call in enumerate(c.calls) if call[0] == "rect" and call[5] == 0x0000FF)
    assert field_goal < ball < first_polygon
    assert kinds.count("polygon") == 4 * len(kernel.world.robots)


def test_no_flags_no_labels_but_the_score_line(kernel):
    c = draw(kernel, ViewFlags())
    assert [t[3] for t in texts(c)] == ["score: 0:0 shot: 60"]


def test_robot_ids_are_player_numbers_in_the_second_colour_above_top_left(kernel):
    c = draw(kernel, ViewFlags(robot_ids=True))
    labels = [t for t in texts(c) if not t[3].startswith("score")]
    robots = kernel.world.robots
    assert [t[3] for t in labels] == [str(r.id % 5) for r in robots]
    for t, r in zip(labels, robots):
        assert (t[1], t[2]) == pytest.approx((r.x - r.radius, r.y + r.radius))
        assert t[4] == r.bg


def test_robot_state_strings_to_the_upper_right(kernel):
    robots = kernel.world.robots
    robots[0].set_display_string("hello")
    c = draw(kernel, ViewFlags(robot_state=True))
    labels = [t for t in texts(c) if not t[3].startswith("score")]
    assert [t[3] for t in labels] == ["hello"] + ["blank"] * (len(robots) - 1)
    for t, r in zip(labels, robots):
        assert (t[1], t[2]) == pytest.approx((r.x + r.radius + 3 * PX, r.y + r.radius))
        assert t[4] == r.bg


def test_id_and_state_come_just_before_their_robot(kernel):
    c = draw(kernel, ViewFlags(robot_ids=True, robot_state=True))
    kinds = [call[0] for call in c.calls]
    first_polygon = kinds.index("polygon")
    assert kinds[first_polygon - 2:first_polygon] == ["text", "text"]


def test_object_info_skips_the_ball_and_objects_without_state(kernel):
    plain = draw(kernel, ViewFlags())
    info = draw(kernel, ViewFlags(object_info=True))
    assert plain.calls == info.calls  # field, corners and ball draw no extra state line


def test_trails_in_the_second_colour_before_every_object(kernel):
    k = kernel
    for _ in range(10):
        k.step()
        record_trails(k.world)
    c = draw(k, ViewFlags(robot_trails=True))
    trail_lines = [call for call in c.calls[1:] if call[0] == "line" and call[6] == 1.0][:5]
    assert trail_lines, "trails are drawn"
    # RecordingCanvas has no polyline: the trail is drawn segment by segment, right after the background
    r0 = k.world.robots[0]
    assert c.calls[1][0] == "line" and c.calls[1][5] == r0.bg
    assert (c.calls[1][1], c.calls[1][2]) == r0.trail[0]


class PolylineCanvas(RecordingCanvas):
    def polyline(self, points, colour, width=1.0):
        self.calls.append(("polyline", tuple(points), colour, width))


def test_trails_use_one_polyline_where_the_canvas_has_it(kernel):
    k = kernel
    for _ in range(5):
        k.step()
        record_trails(k.world)
    c = PolylineCanvas(tuple(k.scene.settings.bounds), PX)
    draw_world(k.world, c, ViewFlags(robot_trails=True), 0x009000, None)
    polys = [call for call in c.calls if call[0] == "polyline"]
    assert [p[2] for p in polys] == [r.bg for r in k.world.robots]
    assert polys[0][1] == tuple(k.world.robots[0].trail)


def test_trails_keep_the_last_100_positions_and_only_moves():
    class R:
        def __init__(self):
            self.x = self.y = 0.0
            self.trail = []

    class W:
        robots = [R()]

    w = W()
    record_trails(w)
    record_trails(w)  # no move: no new point
    assert w.robots[0].trail == [(0.0, 0.0)]
    for i in range(1, 300):
        w.robots[0].x = i * 0.01
        record_trails(w)
    assert len(w.robots[0].trail) == TRAIL_LENGTH == 100
    assert w.robots[0].trail[-1] == (2.99, 0.0)


def test_the_clock_shows_the_kernel_time_of_the_last_step(kernel):
    k = kernel
    assert shown_time(k) == 0
    k.step()
    assert shown_time(k) == 0  # the first step runs at t = 0
    k.step()
    assert shown_time(k) == 50
    c = draw(k, ViewFlags(), shown_time(k))
    assert texts(c)[-1][3] == clock_text(50) == "t = 0.05 s"
    left, _, bottom, _ = k.scene.settings.bounds
    assert texts(c)[-1][1] == pytest.approx(left + 6 * PX)
    assert texts(c)[-1][2] == pytest.approx(bottom + 6 * PX)
    assert texts(c)[-1][4] == 0xFFFFFF  # white reads better on the stock green


def test_a_whole_trial_ends_at_its_timeout_on_the_clock(small_scene):
    k = Kernel(dsc.load(small_scene(timeout=1000)))
    k.start_trial()
    k.run_trial()
    assert k.steps == 21 and shown_time(k) == 1000
