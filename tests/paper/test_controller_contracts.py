"""Contracts the Gymnasium environments rely on: pure observe(advance=False), the terminal reward
on EpisodeRecord, skip_to_next_episode(), and the unclipped state variables."""

from __future__ import annotations

import copy
from math import isfinite

import pytest

from paperkit import INTERCEPTION, SHOOTING, start


def _controller_state(ctl):  # type: ignore[no-untyped-def]
    """Everything observe() could move: the controller's and its adapter's attributes."""
    skip = {"robot", "abstract_robot", "referee", "agent", "adapter", "options", "settings", "context"}
    mine = {k: copy.copy(v) for k, v in vars(ctl).items() if k not in skip}
    adapter = {k: copy.copy(v) for k, v in vars(ctl.adapter).items()
               if k not in ("robot", "ball", "goalie")}
    return mine, adapter


@pytest.mark.parametrize("path", [SHOOTING, INTERCEPTION])
def test_observe_without_advance_is_pure_and_predicts_the_next_observation(path) -> None:  # type: ignore[no-untyped-def]
    kernel, world, ref = start(path, 3, episodes=4, learning="false")
    ctl = world.controllers[0]
    seen: list[list[float]] = []
    start0, step0 = ctl.agent.start, ctl.agent.step
    ctl.agent.start = lambda obs, **kw: (seen.append(list(obs)), start0(obs, **kw))[1]
    ctl.agent.step = lambda r, obs, **kw: (seen.append(list(obs)), step0(r, obs, **kw))[1]
    predicted: list[list[float]] = []
    for _ in range(300):
        if ref.playing:
            before = _controller_state(ctl)
            a = ctl.observe(advance=False)
            assert ctl.observe(advance=False) == a
            assert _controller_state(ctl) == before
            predicted.append(a)
        if kernel.step():
            break
    # every decision the agent took saw the observation predicted just before its step
    assert len(seen) > 50
    assert seen == predicted[:len(seen)]


@pytest.mark.parametrize("path, options", [
    (SHOOTING, {}),
    (SHOOTING, {"max_steps": "3"}),  # time-cap truncations: the step reward
    (INTERCEPTION, {"max_steps": "40"}),
])
def test_records_carry_the_terminal_reward(path, options) -> None:  # type: ignore[no-untyped-def]
    kernel, world, ref = start(path, 2, episodes=6, learning="false", **options)
    seen = []

    def observer(record):  # type: ignore[no-untyped-def]
        # observers run before the next episode is placed: the referee still shows the end
        seen.append((record.last_reward, ref.last_reward, ref.episode, ref.steps))

    ended = []
    listener_end = world.controllers[0].episode_end
    world.controllers[0].episode_end = lambda r, reward, truncated: (
        ended.append(reward), listener_end(r, reward, truncated))[1]
    ref.add_observer(observer)
    kernel.run_trial()
    recs = ref.records
    assert len(recs) == 6
    for rec, (last, ref_last, episode, steps) in zip(recs, seen):
        assert last == ref_last and episode == rec.episode and steps == rec.steps
        if rec.terminal:
            assert last == ref.terminal_reward(rec.outcome)
        else:
            assert last == ref.step_reward
    assert ended == [r.last_reward for r in recs]
    if path == SHOOTING and options:
        assert all(r.outcome == "timeout" and r.last_reward == -1.0 and r.reward == -3.0
                   for r in recs)


def _placed_state(world):  # type: ignore[no-untyped-def]
    """The physical state an episode start sets (positions, headings, velocities, ball clocks)."""
    out = []
    for r in world.robots:
        out.append((r.x, r.y, r.vx, r.vy, r.vr, r.vt, r.sx, r.sy, r.sr, r.st,
                    r.desired_heading, r.desired_speed))
    b = world.ball
    out.append((b.x, b.y, b.vx, b.vy, b.vr, b.vt, b.state, b.shotclock, b.avg,
                b.rando.next_double()))
    return out


@pytest.mark.parametrize("path, steps", [(SHOOTING, 0), (SHOOTING, 23), (INTERCEPTION, 1),
                                         (INTERCEPTION, 57)])
def test_skip_places_the_next_episode_as_a_resumed_run(path, steps) -> None:  # type: ignore[no-untyped-def]
    from tbsim.scenarios import episode_seed

    kernel, world, ref = start(path, 4, episodes=0, learning="false")
    heard: list[object] = []
    ref.add_observer(heard.append)
    for _ in range(steps):
        kernel.step()
    assert ref.episode == 0 and not heard
    ref.skip_to_next_episode()
    assert ref.episode == 1 and ref.current_seed == episode_seed(ref.seed, 1)
    assert ref.records == [] and heard == [] and ref.steps == 0 and ref.ret == 0.0
    assert ref.phase == ("warmup" if path == INTERCEPTION else "play")
    _, world2, ref2 = start(path, 4, episodes=0, learning="false", first_episode=1)
    assert (ref2.episode, ref2.current_seed, ref2.phase) == (1, ref.current_seed, ref.phase)
    assert _placed_state(world) == _placed_state(world2)


def test_skip_needs_a_running_episode() -> None:
    from tbsim.errors import TbsimError

    kernel, world, ref = start(SHOOTING, 1, episodes=1, max_steps=2, learning="false")
    ref.skip_to_next_episode()  # episode 0 abandoned: episode 1 is past the limit
    assert ref.finished and ref.records == []
    with pytest.raises(TbsimError, match="over"):
        ref.skip_to_next_episode()


@pytest.mark.parametrize("path, options", [
    (SHOOTING, {"ball_distance_min": "1.7", "ball_distance_max": "2.4"}),  # beyond 1.5 m
    (INTERCEPTION, {"player_x": "-1.3", "player_y": "-0.7", "ball_x": "1.3", "ball_y": "0.7",
                    "launch_speed": "0.9"}),  # beyond 3.2 m and 0.6 m/s
])
def test_raw_state_variables_clip_to_the_observation(path, options) -> None:  # type: ignore[no-untyped-def]
    kernel, world, ref = start(path, 7, episodes=3, learning="false", **options)
    ctl = world.controllers[0]
    space = ctl.adapter.space
    beyond = 0
    for _ in range(120):
        if ref.playing:
            before = _controller_state(ctl)
            raw = ctl.raw_observation()
            assert _controller_state(ctl) == before  # pure
            obs = ctl.observe(advance=False)
            assert space.clip(raw) == obs  # bit for bit
            beyond += raw != obs
            assert all(isfinite(v) for v in raw)
        if kernel.step():
            break
    assert beyond > 10  # the raw values did leave the tile coder's ranges
