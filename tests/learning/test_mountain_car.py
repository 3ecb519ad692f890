"""Mountain Car as in Sutton & Barto §10.1 and the Sarsa(0) reference numbers (spec §5.1, §5.3)."""

import math

import numpy as np
import pytest

from tbsim.learning import MountainCar, sarsa_mountain_car_runs


def test_first_transition_by_hand():
    env = MountainCar()
    env.reset(seed=0)
    env.position, env.velocity = -0.5, 0.0
    (x, v), r, terminated, truncated, _ = env.step(2)  # A = +1
    v_hand = 0.0 + 0.001 * 1 - 0.0025 * math.cos(3 * -0.5)  # old position
    x_hand = -0.5 + v_hand  # new velocity
    assert v == pytest.approx(0.000823157, abs=1e-9)
    assert (x, v) == (x_hand, v_hand)
    assert r == -1.0 and not terminated and not truncated


def test_velocity_is_clipped():
    env = MountainCar()
    env.reset(seed=0)
    env.position, env.velocity = -0.5, 0.0699
    (_, v), *_ = env.step(2)
    assert v == 0.07
    env.position, env.velocity = 0.0, -0.0699
    (_, v), *_ = env.step(0)
    assert v == -0.07


def test_left_wall_resets_the_velocity():
    env = MountainCar()
    env.reset(seed=0)
    env.position, env.velocity = -1.19, -0.05
    (x, v), _, terminated, _, _ = env.step(0)
    assert x == -1.2 and v == 0.0 and not terminated


def test_termination_exactly_when_x_reaches_the_right_bound():
    env = MountainCar()
    env.reset(seed=0)
    env.position, env.velocity = 0.49, 0.005  # x + v' stays just below 0.5
    (x, _), _, terminated, _, _ = env.step(1)
    assert x < 0.5 and not terminated
    env.position, env.velocity = 0.49, 0.02  # overshoots: clipped to 0.5 and terminal
    (x, v), _, terminated, _, _ = env.step(2)
    assert x == 0.5 and terminated and v > 0
    # unlike Gymnasium, no v >= 0 condition and no 0.6 clip


def test_start_states_are_drawn_from_the_book_interval():
    env = MountainCar(seed=123)
    starts = np.array([env.reset()[0] for _ in range(2000)])
    assert np.all(starts[:, 0] >= -0.6) and np.all(starts[:, 0] < -0.4)
    assert np.all(starts[:, 1] == 0.0)
    assert starts[:, 0].min() < -0.59 and starts[:, 0].max() > -0.41
    assert MountainCar(seed=5).reset()[0] == MountainCar(seed=5).reset()[0]


def test_no_time_limit_by_default_and_optional_truncation():
    env = MountainCar()
    env.reset(seed=1)
    for _ in range(500):
        *_, truncated, _ = env.step(1)
        assert not truncated
    capped = MountainCar(max_episode_steps=3)
    capped.reset(seed=1)
    flags = [capped.step(1)[3] for _ in range(3)]
    assert flags == [False, False, True]


# Spec §5.3: mean steps per episode over episodes 1-50, averaged over 30 independent runs.
# Sarsa(0), tiles3 with IHT(4096), 8 tilings, epsilon = 0, W0 = 0. About 7 s per step size.
@pytest.mark.parametrize("alpha_total,expected", [(0.5, 283.0), (1.0, 236.0)])
def test_sarsa_zero_reference_numbers(alpha_total, expected):
    steps = sarsa_mountain_car_runs(alpha_total, runs=30, episodes=50, seed=2024)
    per_run = steps.mean(axis=1)
    assert abs(per_run.mean() - expected) <= 10.0
