"""Interception scenario facts (descriptions/interception.dsc, spec learning.md §1.4)."""

from __future__ import annotations

from math import atan2, hypot, pi

import pytest

from tbsim.geometry.units import best_turn_rad
from tbsim.scenarios.placement import launch_ball, place_ball, place_robot

from paperkit import INTERCEPTION, run_episodes, start


def test_episode_start() -> None:
    kernel, world, ref = start(INTERCEPTION, 1, episodes=3, learning="false")
    b, p = ref.ball, ref.player
    assert (b.x, b.y) == (0.30, 0.30)
    assert hypot(b.vx, b.vy) == pytest.approx(0.5)
    heading = atan2(b.vy, b.vx) % (2 * pi)
    assert pi <= heading < pi + 0.1  # 180° plus the one-sided kick noise U[0, 0.1) rad
    assert (p.x, p.y) == (-0.50, -0.30)
    assert hypot(b.x - p.x, b.y - p.y) == pytest.approx(1.0)
    assert abs(best_turn_rad(p.st, atan2(0.6, 0.8))) < 1e-12
    assert ref.phase == "warmup"


def test_first_observation_after_one_warmup_step() -> None:
    kernel, world, ref = start(INTERCEPTION, 1, episodes=3, learning="false")
    ctl = world.controllers[0]
    seen = []
    start0 = ctl.agent.start
    ctl.agent.start = lambda obs, **kw: (seen.append(list(obs)), start0(obs, **kw))[1]
    kernel.step()  # warm-up: the ball rolls, the player stands still
    assert seen == [] and (ctl.robot.x, ctl.robot.y) == (-0.50, -0.30)
    kernel.step()
    assert len(seen) == 1
    dist, angle, speed, heading = seen[0]
    b = ref.ball
    assert speed == pytest.approx(0.5, abs=1e-9)  # the warm-up step's displacement / 0.05 s
    assert -pi <= heading < -pi + 0.1  # 180° + noise, wrapped into [-π, π)
    assert -pi <= angle < pi and 0.9 < dist < 1.0


def test_rewards_and_interception() -> None:
    recs = run_episodes(INTERCEPTION, 6, seed=2)
    for r in recs:
        assert r.outcome == "intercept" and r.terminal
        assert r.reward == pytest.approx(-0.1 * (r.steps - 1))  # 0 for the intercepting step


def test_intercept_distance_is_robot_plus_ball_radius() -> None:
    kernel, world, ref = start(INTERCEPTION, 1, episodes=2, learning="false")
    kernel.step()  # into play
    place_ball(ref.ball, 0.0, 0.0, 1)
    place_robot(ref.player, -0.0805, 0.0, 0.0)
    ref.player.set_speed(-1, 0.0)
    ref.maintain_rules()
    kernel.step()  # the player moves 0.015 m towards the ball: now within 0.08
    assert ref.records and ref.records[0].outcome == "intercept"


def test_time_cap_truncates() -> None:
    recs = run_episodes(INTERCEPTION, 2, seed=1, max_steps=5, learning="false")
    assert [(r.outcome, r.steps, r.terminal) for r in recs] == [("timeout", 5, False)] * 2
    assert all(r.reward == pytest.approx(-0.5) for r in recs)


def test_goal_mouths_act_as_walls_and_the_ball_is_never_reset() -> None:
    kernel, world, ref = start(INTERCEPTION, 1, episodes=5, learning="false", max_steps=600)
    ctl = world.controllers[0]
    ctl.act = ctl.hold  # the player stands still in a corner
    kernel.step()
    place_robot(ref.player, 1.2, -0.6, 0.0)
    place_ball(ref.ball, -1.2, 0.0, 1)
    launch_ball(ref.ball, 0.5, pi)
    ref.maintain_rules()
    b = ref.ball
    xs = []
    for _ in range(300):  # 15 s: the ball comes to rest, far beyond the stuck-ball rule's reach
        kernel.step()
        xs.append(b.x)
    assert not ref.records and b.west_score == 0 and b.east_score == 0
    assert -1.37 < min(xs) < -1.30  # reflected at the goal line, inside the mouth
    assert b.vr == 0.0 and b.x > -1.3 and (b.x, b.y) != (0.0, 0.0)  # at rest where it stopped


def test_randomised_launch() -> None:
    kernel, world, ref = start(INTERCEPTION, 4, episodes=30, randomise_launch="true",
                               learning="false", max_steps=1)
    launches = []
    orig = ref.start_episode

    def spy(rng, seed):  # type: ignore[no-untyped-def]
        orig(rng, seed)
        launches.append((hypot(ref.ball.vx, ref.ball.vy), atan2(ref.ball.vy, ref.ball.vx) % (2 * pi)))

    ref.start_episode = spy
    kernel.run_trial()
    assert len(launches) == 29
    for speed, heading in launches:
        assert 0.3 <= speed <= 0.5
        assert pi - 0.35 <= heading <= pi + 0.35 + 0.1
    assert len({round(s, 9) for s, _ in launches}) == 29
