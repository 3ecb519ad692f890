"""A mid-episode reset skips to the next episode in the same world (EpisodeReferee.
skip_to_next_episode): it must give exactly the episode a rebuilt world gives (the native resume
path, which the environments used before)."""

from __future__ import annotations

import numpy as np
import pytest

gym = pytest.importorskip("gymnasium")

from tbsim.envs import InterceptionEnv, ShootingEnv

#: an option at its scenario default: passing it to reset() forces a rebuild of the world
REBUILD = {"shooting": {"reward_step": -1.0}, "interception": {"reward_step": -0.1}}


def _physical(env):  # type: ignore[no-untyped-def]
    w = env.world
    b = w.ball
    return ([(r.x, r.y, r.vx, r.vy, r.st, r.desired_heading, r.desired_speed) for r in w.robots]
            + [(b.x, b.y, b.vx, b.vy)])


def _comparable(info):  # type: ignore[no-untyped-def]
    """The info dict without the simulated clock (a rebuilt world restarts it), arrays as lists."""
    return {k: v.tolist() if isinstance(v, np.ndarray) else v
            for k, v in info.items() if k != "sim_time"}


def _episode(env, obs, info, actions):  # type: ignore[no-untyped-def]
    """The rest of the current episode under a fixed action list: everything it returns and
    the physical state each step."""
    out = [(obs.tolist(), _comparable(info), _physical(env))]
    for a in actions:
        obs, r, te, tr, info = env.step(a)
        out.append((obs.tolist(), r, te, tr, _comparable(info), _physical(env)))
        if te or tr:
            return out
    return out


def _skip_vs_rebuild(cls, seed, abandon_after, actions, **kwargs):  # type: ignore[no-untyped-def]
    skipping, rebuilding = cls(**kwargs), cls(**kwargs)
    results = []
    for env, options in ((skipping, None), (rebuilding, REBUILD[skipping.scenario])):
        env.reset(seed=seed)
        for a in actions[:abandon_after]:
            _, _, te, tr, _ = env.step(a)
            assert not (te or tr), "the episode must still run when it is abandoned"
        old_world = env.world
        obs, info = env.reset(options=options)
        assert (env.world is old_world) == (options is None)  # skipped in place / rebuilt
        assert info["episode_index"] == 1
        results.append(_episode(env, obs, info, actions))
    assert results[0] == results[1]
    return results[0]


@pytest.mark.parametrize("abandon_after", [0, 1, 12, 40])
def test_shooting_skip_is_the_rebuilt_episode(abandon_after) -> None:  # type: ignore[no-untyped-def]
    rng = np.random.default_rng(abandon_after)
    actions = [int(a) for a in rng.integers(0, 19, 200)]
    out = _skip_vs_rebuild(ShootingEnv, 13, abandon_after, actions)
    assert len(out) > 5


def test_shooting_continuous_skip_after_a_kick_is_the_rebuilt_episode() -> None:
    # drive at the ball and kick: the abandoned episode leaves a moving ball and robot behind
    actions = [np.array([0.0, 1.0, 1.0], dtype=np.float32)] * 200
    env = ShootingEnv(continuous=True)
    env.reset(seed=6)
    for _ in range(3):
        env.step(actions[0])
    assert env.controller.robot.vx != 0.0 or env.world.ball.vx != 0.0
    _skip_vs_rebuild(ShootingEnv, 6, 3, actions, continuous=True)


@pytest.mark.parametrize("abandon_after, options", [
    (0, {}),
    (9, {"randomise_launch": True}),
    (30, {"randomise_launch": True}),
])
def test_interception_skip_is_the_rebuilt_episode(abandon_after, options) -> None:  # type: ignore[no-untyped-def]
    rng = np.random.default_rng(abandon_after)
    actions = [int(a) for a in rng.integers(0, 11, 600)]
    _skip_vs_rebuild(InterceptionEnv, 5, abandon_after, actions, options=options)


def test_interception_skip_forgets_the_ball_heading() -> None:
    # A ball at rest reports the heading kept from before: 0 at an episode start. The player
    # chases and pushes the ball (no interception at distance 0), so the abandoned episode
    # leaves a heading behind that the next episode must not see (a rebuilt world has none).
    options = {"launch_speed": 0.0, "intercept_distance": 0.0}
    env = InterceptionEnv(options=options)
    env.reset(seed=1)
    for _ in range(120):
        obs, *_ = env.step(5)
    assert obs[3] != 0.0  # the pushed ball has moved: a heading is kept
    out = _skip_vs_rebuild(InterceptionEnv, 1, 120, [5] * 600, options=options)
    assert out[0][0][3] == 0.0


def test_time_limit_truncation_keeps_the_world() -> None:
    env = gym.make("tbsim/Interception-v0", max_episode_steps=5)
    env.reset(seed=2)
    world = env.unwrapped.world
    for _ in range(5):
        _, _, te, tr, _ = env.step(10)
    assert tr and not te
    _, info = env.reset()
    assert env.unwrapped.world is world and info["episode_index"] == 1


def test_changing_options_after_a_natural_end_plays_the_next_episode_not_the_one_after():
    import gymnasium as gym

    import tbsim.envs  # noqa: F401 - registers the ids

    env = gym.make("tbsim/Shooting-v0").unwrapped
    env.reset(seed=5)
    done = False
    while not done:
        _, _, term, trunc, _ = env.step(env.action_space.sample())
        done = term or trunc
    assert env._session.referee.episode == 1
    env.reset(options={"goalie": "patrol"})
    assert env._session.referee.episode == 1
