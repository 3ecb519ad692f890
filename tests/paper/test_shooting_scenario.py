"""Shooting scenario facts (descriptions/shooting.dsc, spec learning.md §1.3)."""

from __future__ import annotations

from math import atan2, hypot, pi

import pytest

from tbsim.scenarios.placement import launch_ball, place_ball, place_robot
from tbsim.geometry.units import best_turn_rad

from paperkit import SHOOTING, run_episodes, start


def _starts(n: int, seed: int = 3) -> list[tuple[float, ...]]:
    kernel, world, ref = start(SHOOTING, seed, episodes=n, learning="false")
    seen = []
    orig = ref.start_episode

    def spy(rng, noise_seed):  # type: ignore[no-untyped-def]
        orig(rng, noise_seed)
        a, g, b = ref.attacker, ref.goalie, ref.ball
        seen.append((b.x, b.y, b.vx, b.vy, a.x, a.y, a.st, g.x, g.y))

    b, a, g = ref.ball, ref.attacker, ref.goalie
    seen.append((b.x, b.y, b.vx, b.vy, a.x, a.y, a.st, g.x, g.y))
    ref.start_episode = spy
    kernel.run_trial()
    return seen[:n]


def test_episode_start_positions() -> None:
    for bx, by, vx, vy, ax, ay, ast, gx, gy in _starts(15):
        assert 0.57 <= bx <= 0.97 and -0.30 <= by <= 0.30
        assert vx == 0.0 and vy == 0.0  # at rest
        assert gx == pytest.approx(1.27) and -0.20 <= gy <= 0.20
        # attacker 0.08 behind the ball on the line goal centre -> ball, facing the goal centre
        assert hypot(ax - bx, ay - by) == pytest.approx(0.08, abs=1e-12)
        assert atan2(ay - by, ax - bx) == pytest.approx(atan2(by, bx - 1.37), abs=1e-9)
        assert abs(best_turn_rad(ast, atan2(-ay, 1.37 - ax))) < 1e-9


def test_starts_differ_between_episodes_and_follow_the_seed() -> None:
    a = _starts(4, seed=3)
    assert len({s[:2] for s in a}) == 4
    assert a == _starts(4, seed=3)
    assert a != _starts(4, seed=4)


def _one_step_outcome(setup) -> tuple[str, float, int, bool]:  # type: ignore[no-untyped-def]
    kernel, world, ref = start(SHOOTING, 1, episodes=2, learning="false")
    setup(ref)
    ref.maintain_rules()  # as after the referee's own placement (stuck-ball reset off)
    kernel.step()
    rec = ref.records[0]
    return rec.outcome, rec.reward, rec.steps, rec.terminal


def test_goal_pays_100() -> None:
    def setup(ref):  # type: ignore[no-untyped-def]
        place_robot(ref.goalie, 1.27, 0.6, pi / 2)
        place_robot(ref.attacker, 0.0, -0.5, 0.0)
        place_ball(ref.ball, 1.355, 0.0, 1)
        launch_ball(ref.ball, 0.5, 0.0)
    assert _one_step_outcome(setup) == ("goal", 100.0, 1, True)


def test_goalie_touch_is_a_save_paying_0() -> None:
    def setup(ref):  # type: ignore[no-untyped-def]
        place_robot(ref.goalie, 1.27, 0.0, pi / 2)
        place_robot(ref.attacker, 0.0, -0.5, 0.0)
        place_ball(ref.ball, 1.20, 0.0, 1)
    assert _one_step_outcome(setup) == ("saved", 0.0, 1, True)


def test_end_wall_outside_the_mouth_is_wide() -> None:
    def setup(ref):  # type: ignore[no-untyped-def]
        place_robot(ref.goalie, 1.27, -0.2, pi / 2)
        place_robot(ref.attacker, 0.0, -0.5, 0.0)
        place_ball(ref.ball, 1.30, 0.5, 1)
        launch_ball(ref.ball, 0.5, 0.0)
    kernel, world, ref = start(SHOOTING, 1, episodes=2, learning="false")
    setup(ref)
    ref.maintain_rules()
    for _ in range(5):
        kernel.step()
        if ref.records:
            break
    rec = ref.records[0]
    assert (rec.outcome, rec.reward, rec.terminal) == ("wide", -(rec.steps - 1), True)


def test_ball_at_rest_after_a_kick_is_a_miss() -> None:
    def setup(ref):  # type: ignore[no-untyped-def]
        place_robot(ref.goalie, 1.27, 0.0, pi / 2)
        place_robot(ref.attacker, -1.0, -0.5, 0.0)
        place_ball(ref.ball, 0.0, 0.5, 1)
        ref.report_kick()
    assert _one_step_outcome(setup) == ("stopped", 0.0, 1, True)


def test_time_cap_truncates_paying_minus_1_per_step() -> None:
    recs = run_episodes(SHOOTING, 3, seed=2, max_steps=3, learning="false")
    assert [(r.outcome, r.reward, r.steps, r.terminal) for r in recs] == [("timeout", -3.0, 3, False)] * 3


def test_every_step_before_the_end_pays_minus_1() -> None:
    recs = run_episodes(SHOOTING, 20, seed=5)
    for r in recs:
        end = {"goal": 100.0, "timeout": -1.0}.get(r.outcome, 0.0)
        assert r.reward == pytest.approx(-(r.steps - 1) + end)
    assert {r.outcome for r in recs} <= {"goal", "saved", "wide", "stopped", "own_goal", "timeout"}


def test_goalie_stays_on_its_line_and_tracks_the_ball() -> None:
    kernel, world, ref = start(SHOOTING, 1, episodes=5, learning="false", max_steps=200)
    place_robot(ref.attacker, -1.0, -0.6, 0.0)  # out of the way; the ball waits at y = 0.2
    place_ball(ref.ball, 0.5, 0.2, 1)
    place_robot(ref.goalie, 1.27, -0.2, pi / 2)
    ref.maintain_rules()
    for _ in range(40):  # 2 s: 0.4 m at 0.3 m/s is enough
        kernel.step()
    g = ref.goalie
    assert abs(g.x - 1.27) < 0.02
    assert abs(g.y - 0.2) < 0.01
