"""Contracts the Gymnasium environments rely on: pure observe(advance=False), the terminal reward
on EpisodeRecord, skip_to_next_episode(), and the unclipped state variables."""

from __future__ import annotations

import copy

import pytest

from paperkit import INTERCEPTION, SHOOTING, start


def _controller_state(ctl):  # type: ignore[no-untyped-def]
    """Everything observe() could move: the controller's and its adapter's attributes."""
    skip = {"robot", "abstract_robot", "referee", "agent", "adapter", "options", "settings"}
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
