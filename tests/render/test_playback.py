"""The viewer's engine without a window: pacing, pause / step / restart, trials and errors."""

from __future__ import annotations

import pytest

from tbsim import dsc
from tbsim.kernel import Kernel
from tbsim.plugins import build_registry, make_plugin_manager
from tbsim.render.playback import Playback, parse_speed, speed_label


class FakeClock:
    """Wall time that moves only when told to, plus a fixed cost per reading while stepping."""

    def __init__(self) -> None:
        self.t = 100.0
        self.per_read = 0.0

    def __call__(self) -> float:
        self.t += self.per_read
        return self.t


def factory(path: str, paths: list[str] | None = None, trials: int | None = None):
    scene = dsc.load(path)

    def make():
        pm = make_plugin_manager()
        return Kernel(scene, registry=build_registry(pm, paths=paths or []), plugin_manager=pm,
                      trials=trials)

    return make


@pytest.fixture
def clock():
    return FakeClock()


def test_speed_words():
    assert parse_speed("1") == 1.0 and parse_speed("x4") == 4.0 and parse_speed("×0.5") == 0.5
    assert parse_speed("max") is None and parse_speed("fastest") is None
    with pytest.raises(ValueError):
        parse_speed("0")
    assert speed_label(None) == "fastest" and speed_label(2.0) == "×2"


def test_opens_paused_at_step_zero(small_scene, clock):
    pb = Playback(factory(small_scene()), clock=clock)
    assert not pb.running and pb.kernel.steps == 0
    clock.t += 10
    assert pb.tick() == 0  # paused: nothing runs however much time passes


@pytest.mark.parametrize("speed, steps_per_second", [(1.0, 20), (0.5, 10), (4.0, 80)])
def test_real_time_pace_times_the_factor(small_scene, clock, speed, steps_per_second):
    pb = Playback(factory(small_scene(timeout=100000)), speed=speed, clock=clock)
    pb.start()
    total = 0
    for _ in range(100):  # one second of 10 ms ticks
        clock.t += 0.01
        total += pb.tick()
    assert total == steps_per_second  # timestep 50 ms: 20 steps per real second at ×1


def test_a_slow_machine_does_not_build_up_a_backlog(small_scene, clock):
    pb = Playback(factory(small_scene(timeout=100000)), speed=1.0, clock=clock)
    pb.start()
    clock.t += 30.0  # the window was frozen for 30 s
    ran = pb.tick(budget_s=10.0)
    assert ran <= 6  # at most a quarter second of steps is caught up, not 600


def test_fastest_runs_for_the_time_budget_only(small_scene, clock):
    pb = Playback(factory(small_scene(timeout=100000)), speed=None, clock=clock)
    pb.start()
    clock.per_read = 0.001  # each step "costs" about a millisecond of wall time
    ran = pb.tick(budget_s=0.02)
    assert 5 <= ran <= 25
    assert pb.running


def test_single_step_pauses_and_runs_exactly_one(small_scene, clock):
    pb = Playback(factory(small_scene()), clock=clock)
    pb.start()
    assert pb.single_step() == 1
    assert not pb.running and pb.kernel.steps == 1
    assert pb.single_step() == 1 and pb.kernel.steps == 2


def test_restart_builds_the_scene_again(small_scene, clock):
    pb = Playback(factory(small_scene()), clock=clock)
    first = pb.kernel
    for _ in range(7):
        pb.single_step()
    positions = [(r.x, r.y) for r in pb.world.robots]
    pb.restart()
    assert pb.kernel is not first and pb.kernel.steps == 0
    for _ in range(7):
        pb.single_step()
    assert [(r.x, r.y) for r in pb.world.robots] == positions  # same seed, same game


def test_the_run_finishes_at_the_timeout_and_reports(small_scene, clock):
    pb = Playback(factory(small_scene(timeout=1000)), speed=None, clock=clock)
    pb.start()
    for _ in range(100):
        clock.t += 1
        pb.tick(budget_s=10.0)
    assert pb.finished and not pb.running
    assert pb.kernel.steps == 21
    assert len(pb.kernel.result.trials) == 1
    assert "finished" in pb.status_text() and "t = 1.00 s" in pb.status_text()
    pb.start()
    assert not pb.running  # nothing left to play
    assert pb.single_step() == 0


def test_trials_follow_one_another(small_scene, clock):
    pb = Playback(factory(small_scene(timeout=500), trials=2), speed=None, clock=clock)
    pb.start()
    pb.tick(budget_s=10.0)
    assert pb.finished
    assert [t.steps for t in pb.kernel.result.trials] == [11, 10]


def test_a_control_system_error_stops_the_run_and_is_kept(small_scene, broken_team, clock):
    pb = Playback(factory(small_scene(east="Broken"), paths=[broken_team(step=4)]), speed=None,
                  clock=clock)
    pb.start()
    ran = pb.tick(budget_s=10.0)
    assert ran == 3 and not pb.running and not pb.finished
    text = pb.error_text()
    assert "Broken" in text and "deliberate failure" in text and "RuntimeError" in text
    assert "stopped by an error" in pb.status_text()
    assert pb.single_step() == 0  # stays stopped until restarted
    pb.restart()
    assert pb.error is None and pb.kernel.steps == 0


def test_open_keeps_the_current_scene_when_the_new_one_is_bad(small_scene, tmp_path, clock):
    pb = Playback(factory(small_scene()), clock=clock)
    pb.single_step()
    kernel = pb.kernel

    def bad():
        raise RuntimeError("cannot load")

    with pytest.raises(RuntimeError):
        pb.open(bad)
    assert pb.kernel is kernel and pb.kernel.steps == 1
    pb.open(factory(small_scene(timeout=500, name="other.dsc")))
    assert pb.kernel is not kernel and pb.kernel.steps == 0
    assert pb.kernel.timeout == 500


def test_score_comes_from_the_ball(small_scene, clock):
    pb = Playback(factory(small_scene()), clock=clock)
    assert pb.score() == (0, 0)
    pb.world.ball.west_score = 2
    assert "West 2 : 0 East" in pb.status_text()
