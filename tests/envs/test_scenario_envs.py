"""The paper's scenarios as Gymnasium environments (spec learning.md §6.3, §1.3, §1.4)."""

from __future__ import annotations

import importlib.util
import warnings
from math import pi

import numpy as np
import pytest

gym = pytest.importorskip("gymnasium")
from gymnasium.utils.env_checker import check_env

import tbsim.envs  # noqa: F401  (registers the ids)
from tbsim.envs import InterceptionEnv, ShootingEnv
from tbsim.errors import TbsimError
from tbsim.learning import run_episode

SCENARIO_IDS = ["tbsim/Shooting-v0", "tbsim/ShootingContinuous-v0", "tbsim/Interception-v0",
                "tbsim/InterceptionContinuous-v0", "tbsim/Intercept-v0"]


def native_returns(scenario: str, seed: int, episodes: int, **options: str) -> list[float]:
    from tbsim.envs.session import scene_path
    from tbsim.experiments.runner import LearningRunSpec, execute_run

    spec = LearningRunSpec(scenario=scene_path(scenario), run=0, seed=seed, episodes=episodes,
                   save_weights=False, options=tuple(options.items()))
    return list(execute_run(spec).returns)


def env_returns(env, seed: int, episodes: int) -> list[float]:
    agent = env.unwrapped.make_agent(seed)
    return [run_episode(env, agent, seed=seed if e == 0 else None).total_reward
            for e in range(episodes)]


def rollout(env, seed: int, actions: list) -> list[tuple]:
    """(obs, reward, terminated, truncated) of a fixed action sequence over several episodes."""
    out = []
    obs, _ = env.reset(seed=seed)
    out.append((obs.tolist(),))
    for a in actions:
        obs, r, te, tr, _ = env.step(a)
        out.append((obs.tolist(), r, te, tr))
        if te or tr:
            obs, _ = env.reset()
            out.append((obs.tolist(),))
    return out


# -- spaces: the paper's state variables and action sets ------------------------------------------

def test_shooting_spaces_are_the_specs():
    env = ShootingEnv()
    assert env.observation_space == gym.spaces.Box(
        np.array([0, 0, -pi / 2, -pi / 2]), np.array([1.5, 1.5, pi / 2, pi / 2]), dtype=np.float64)
    assert env.action_space == gym.spaces.Discrete(19)
    assert env.actions_deg == tuple(float(-27 + 3 * k) for k in range(19))
    assert env.state_names == ("distance_ball_goal", "distance_ball_goalie", "angle_ball_goal",
                               "angle_ball_goalie")
    assert env.max_steps == 200 and env.gamma == 0.93


def test_interception_spaces_are_the_specs():
    env = InterceptionEnv()
    assert env.observation_space == gym.spaces.Box(
        np.array([0, -pi, 0, -pi]), np.array([3.2, pi, 0.6, pi]), dtype=np.float64)
    assert env.action_space == gym.spaces.Discrete(11)
    assert env.actions_deg == tuple(float(-75 + 15 * k) for k in range(11))
    assert env.max_steps == 600


def test_continuous_variants():
    s = ShootingEnv(continuous=True)
    assert s.action_space == gym.spaces.Box(np.array([-1, 0, -1], dtype=np.float32),
                                            np.array([1, 1, 1], dtype=np.float32))
    i = InterceptionEnv(continuous=True)
    assert i.action_space == gym.spaces.Box(np.array([-1, 0], dtype=np.float32),
                                            np.array([1, 1], dtype=np.float32))
    assert s.observation_space == ShootingEnv().observation_space


def test_registered_ids_and_time_limits():
    caps = {"tbsim/Shooting-v0": 200, "tbsim/Interception-v0": 600, "tbsim/Intercept-v0": 600}
    for env_id, cap in caps.items():
        env = gym.make(env_id)
        assert env.spec.max_episode_steps == cap
        assert env.unwrapped.max_steps is None  # the cap is TimeLimit's only


# -- conformance -------------------------------------------------------------------------------

@pytest.mark.parametrize("env_id", SCENARIO_IDS)
def test_check_env(env_id):
    # without Pillow (the images extra) everything but rendering is checked
    pillow = importlib.util.find_spec("PIL") is not None
    env = gym.make(env_id, render_mode="rgb_array" if pillow else None)
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # no checker warning either
        check_env(env.unwrapped, skip_render_check=not pillow)
    env.close()


# -- the native path and the Gymnasium path are the same learning run ---------------------------

def test_shooting_env_reproduces_the_native_run():
    # the same Sarsa(λ) agent (tile offsets, exploration seed) through reset/step gives the
    # native `tbsim learn` episodes return for return, time-cap truncations (-200) included
    native = native_returns("shooting", 11, 25)
    assert -200.0 in native
    assert env_returns(ShootingEnv(), 11, 25) == native


def test_registered_shooting_with_time_limit_reproduces_the_native_run():
    # gym.make: TimeLimit truncates, the world is rebuilt at the next episode (native resume)
    native = native_returns("shooting", 11, 25)
    assert env_returns(gym.make("tbsim/Shooting-v0"), 11, 25) == native


def test_interception_env_reproduces_the_native_run():
    native = native_returns("interception", 5, 6)
    assert env_returns(gym.make("tbsim/Interception-v0"), 5, 6) == native


def test_observations_are_the_native_controllers():
    # the agent inside the kernel (fed by the native controller's observe()) sees exactly the
    # observation the environment returned before it
    env = InterceptionEnv()
    obs, _ = env.reset(seed=2)
    rng = np.random.default_rng(0)
    for _ in range(60):
        obs_before = obs
        obs, _r, te, tr, _ = env.step(int(rng.integers(11)))
        agent = env.controller.agent
        assert agent.last_observation == obs_before.tolist()
        if te or tr:
            break
        assert env.observation_space.contains(obs)


def test_decision_interval_sums_rewards_like_the_native_controller():
    env = ShootingEnv(decision_interval=3)
    env.reset(seed=4)
    _, r1, *_ = env.step(9)
    _obs, r2, _te, _tr, info = env.step(9)
    assert info["sim_steps"] == 3
    g = env.gamma
    assert r1 == pytest.approx(-(1 + g + g * g))
    assert info["discount"] == pytest.approx(g ** 3)
    env.step(9)  # the controller's next decision receives the previous sum and γ^3
    agent = env.controller.agent
    assert agent.last_reward == r2 and agent.last_discount == pytest.approx(g ** 3)


# -- seeding -----------------------------------------------------------------------------------

@pytest.mark.parametrize("cls, continuous", [(ShootingEnv, False), (ShootingEnv, True),
                                             (InterceptionEnv, False)])
def test_same_seed_same_episodes(cls, continuous):
    env = cls(continuous=continuous, max_steps=40)
    rng = np.random.default_rng(1)
    actions = [env.action_space.sample() for _ in range(150)]
    first = rollout(env, 21, actions)
    assert rollout(env, 21, actions) == first
    assert rollout(cls(continuous=continuous, max_steps=40), 21, actions) == first
    assert rollout(env, 22, actions) != first
    del rng


def test_unseeded_resets_follow_the_seeded_one():
    env = ShootingEnv()
    a, _ = env.reset(seed=8)
    b, _ = env.reset()
    env2 = ShootingEnv()
    assert np.array_equal(env2.reset(seed=8)[0], a)
    assert np.array_equal(env2.reset()[0], b)
    assert not np.array_equal(a, b)


def test_reset_mid_episode_starts_the_next_native_episode():
    env = ShootingEnv()
    env.reset(seed=3)
    for _ in range(5):
        env.step(0)
    obs, info = env.reset()  # abandon episode 0
    assert info["episode_index"] == 1
    fresh = ShootingEnv()
    fresh.reset(seed=3)
    obs0, info0 = fresh.reset()  # episode 0 never stepped: episode 1 too
    assert info0["episode_index"] == 1 and np.array_equal(obs, obs0)


def test_reset_options_override_the_start_for_one_episode():
    env = InterceptionEnv()
    obs, _ = env.reset(seed=1, options={"player_x": 0.3, "player_y": -0.3})
    assert obs[0] == pytest.approx(0.6, abs=0.03)  # ball (0.30, 0.30) after one warm-up step
    obs2, _ = env.reset()
    assert obs2[0] == pytest.approx(1.0, abs=0.03)  # back to the default (-0.5, -0.3)


# -- episode ends, rewards and info -------------------------------------------------------------

def test_interception_chase_ends_with_an_interception():
    env = InterceptionEnv()
    env.reset(seed=0)
    total, steps = 0.0, 0
    while True:
        _, r, te, tr, info = env.step(5)  # δ = 0: chase the ball
        total += r
        steps += 1
        if te or tr:
            break
    assert te and not tr
    assert info["event"] == "intercept" and info["outcome"] == "intercept"
    assert r == 0.0 and total == pytest.approx(-0.1 * (steps - 1))
    assert info["episode_return"] == pytest.approx(total)


def test_shooting_rewards_and_events():
    env = ShootingEnv()
    events = set()
    env.reset(seed=0)
    for _ in range(30):
        total, steps = 0.0, 0
        while True:
            _, r, te, tr, info = env.step(9)  # kick at the goal centre
            total += r
            steps += 1
            if te or tr:
                break
        events.add(info["event"])
        if info["event"] == "goal":
            assert r == 100.0 and total == 100.0 - (steps - 1)
        elif info["event"] == "miss":
            assert r == 0.0 and info["outcome"] in ("saved", "wide", "stopped", "own_goal")
        else:
            assert tr and info["outcome"] == "timeout" and steps == 200 and r == -1.0
        env.reset()
    assert "goal" in events and "miss" in events


def test_time_cap_truncates_once():
    env = InterceptionEnv(continuous=True, max_steps=7)
    env.reset(seed=0)
    for k in range(7):
        _, _r, te, tr, info = env.step(np.array([1.0, 0.0], dtype=np.float32))  # stand still
    assert (te, tr, info["outcome"], info["event"]) == (False, True, "timeout", None)
    limited = gym.make("tbsim/Interception-v0", max_episode_steps=7)
    limited.reset(seed=0)
    for k in range(7):
        _, _, te, tr, _ = limited.step(0)
    assert (te, tr) == (False, True)


def test_step_after_the_end_needs_a_reset():
    env = ShootingEnv(max_steps=1)
    with pytest.raises(TbsimError, match="reset"):
        env.step(0)
    env.reset(seed=0)
    env.step(0)
    with pytest.raises(TbsimError, match="reset"):
        env.step(0)


def test_a_scene_without_learning_controller_is_refused():
    from tbsim.envs import LearningScenarioEnv

    with pytest.raises(TbsimError, match="exactly one learning controller"):
        LearningScenarioEnv("robocup")


def test_math_modes_coexist():
    exact = rollout(ShootingEnv(max_steps=30), 5, [9] * 40)
    fast_env = ShootingEnv(max_steps=30, math="fast")
    rollout(fast_env, 5, [9] * 40)
    assert rollout(ShootingEnv(max_steps=30), 5, [9] * 40) == exact


def test_standard_wrappers_and_vector_envs():
    env = gym.wrappers.RecordEpisodeStatistics(gym.make("tbsim/Interception-v0"))
    env.reset(seed=0)
    while True:
        _, _, te, tr, info = env.step(5)
        if te or tr:
            break
    assert info["episode"]["l"] == info["steps"] and info["event"] == "intercept"
    vec = gym.make_vec("tbsim/Shooting-v0", num_envs=2, vectorization_mode="sync")
    obs, _ = vec.reset(seed=[1, 2])
    assert obs.shape == (2, 4) and not np.array_equal(obs[0], obs[1])
    for _ in range(30):
        obs, _r, te, tr, _ = vec.step(np.array([9, 9]))
    assert obs.shape == (2, 4)
