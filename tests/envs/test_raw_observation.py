"""info["raw_observation"]: the state variables before clipping (spec learning.md §6.3)."""

from __future__ import annotations

import numpy as np
import pytest

gym = pytest.importorskip("gymnasium")

from tbsim.envs import InterceptionEnv, ShootingEnv


def _check_episodes(env, seed, actions):  # type: ignore[no-untyped-def]
    """Every returned observation is its raw values clipped to the space; counts the steps
    where clipping changed something."""
    space = env.observation_space
    obs, info = env.reset(seed=seed)
    wrap = np.array(env.controller.adapter.space.wrap)
    clipped = 0
    for a in actions:
        raw = info["raw_observation"]
        assert raw.dtype == np.float64 and raw.shape == (4,)
        expected = np.where(wrap, raw, np.clip(raw, space.low, space.high))
        assert np.array_equal(obs, expected)
        clipped += not np.array_equal(obs, raw)
        obs, _r, te, tr, info = env.step(a)
        if te or tr:
            assert np.array_equal(obs, np.where(wrap, info["raw_observation"],
                                                np.clip(info["raw_observation"], space.low,
                                                        space.high)))
            obs, info = env.reset()
    return clipped


def test_shooting_raw_values_beyond_the_coder_ranges():
    # balls 1.7-2.4 m from the goal: the distances exceed the 1.5 m range
    env = ShootingEnv(max_steps=30, options={"ball_distance_min": 1.7, "ball_distance_max": 2.4})
    assert _check_episodes(env, 3, [9] * 100) > 50


def test_interception_raw_values_beyond_the_coder_ranges():
    # a 0.9 m/s launch from 3.5 m away: speed (0.6 m/s) and distance (3.2 m) are clipped
    env = InterceptionEnv(max_steps=20, options={"player_x": -1.3, "player_y": -0.7,
                                                  "ball_x": 1.3, "ball_y": 0.7,
                                                  "launch_speed": 0.9})
    assert _check_episodes(env, 1, [5] * 60) > 10


def test_raw_observation_with_the_default_scenarios():
    for cls in (ShootingEnv, InterceptionEnv):
        env = cls(continuous=True, max_steps=25)
        _check_episodes(env, 2, [env.action_space.sample() for _ in range(60)])
