"""Behaviour that follows from the definitions (spec §5.5) and the shared agent interface."""

import math
from collections import Counter

import numpy as np
import pytest

from tbsim.learning import (
    AGENT_CLASSES,
    GridTileCoder,
    MountainCar,
    NaiveQLambda,
    SarsaLambda,
    TrueOnlineSarsaLambda,
    WatkinsQLambda,
    make_agent,
    run_episode,
)
from tbsim.learning import reference as ref


class Cells:
    """features(obs) = [obs]: one tile per integer state (a tabular coder)."""

    num_tilings = 1

    def __init__(self, n):
        self.n_features = n

    def __call__(self, obs):
        return np.array([obs], dtype=np.intp)


def mc_grid():
    return GridTileCoder([-1.2, -0.07], [0.5, 0.07], [8, 8], 8, seed=2)


def run(agent, episodes, seed=0, max_steps=400):
    env = MountainCar(seed=seed)
    for _ in range(episodes):
        run_episode(env, agent, max_steps=max_steps)
    return agent


def test_with_epsilon_zero_watkins_naive_and_sarsa_coincide():
    kw = dict(alpha=0.3 / 8, gamma=0.93, lam=0.9, epsilon=0.0, seed=4, traces="replacing")
    weights = []
    for cls in (SarsaLambda, WatkinsQLambda, NaiveQLambda):
        c = mc_grid()
        weights.append(run(cls(3, c.n_features, c, **kw), 4).weights.copy())
    assert np.abs(weights[0]).max() > 0.5
    assert np.array_equal(weights[0], weights[1])
    assert np.array_equal(weights[1], weights[2])


def test_an_exploratory_action_that_ties_for_greedy_does_not_cut():
    agent = WatkinsQLambda(2, 10, Cells(10), alpha=0.1, gamma=0.9, lam=0.9, epsilon=1.0, seed=1,
                           zmin=0.0)
    agent.start(0)
    for s in range(1, 6):  # all weights stay 0 for unvisited pairs: every action ties
        agent.weights[:, s] = 0.0
        agent.step(0.0, s)
    assert agent.n_traces == 6


def test_the_watkins_cut_empties_the_store_and_keeps_only_the_new_features():
    agent = WatkinsQLambda(2, 10, Cells(10), alpha=0.1, gamma=0.9, lam=0.9, epsilon=0.0, seed=1,
                           zmin=0.0)
    agent.start(0, action=0)
    agent.step(0.0, 1, action=0)
    assert agent.n_traces == 2
    agent.weights[:, 2] = [1.0, 0.0]  # action 1 is strictly worse at state 2
    agent.step(0.0, 2, action=1)
    assert agent.eligibility() == {(1, 2): 1.0}
    # a greedy action decays instead
    agent.weights[:, 3] = [0.0, 5.0]
    agent.step(0.0, 3, action=1)
    assert agent.eligibility() == pytest.approx({(1, 2): 0.81, (1, 3): 1.0})


def test_post_update_variant_decides_on_updated_values():
    agent = WatkinsQLambda(2, 4, Cells(4), alpha=1.0, gamma=1.0, lam=1.0, epsilon=0.0, seed=0,
                           zmin=0.0, cut_on="post_update")
    agent.start(0, action=0)
    agent.weights[:, 1] = [0.0, 0.0]
    agent.step(-1.0, 1, action=0)
    assert agent.eligibility() == {(0, 0): 1.0, (0, 1): 1.0}
    with pytest.raises(ValueError):
        WatkinsQLambda(2, 4, Cells(4), alpha=1, gamma=1, lam=1, epsilon=0, cut_on="later")


def test_single_tiling_lambda_zero_is_tabular_sarsa():
    coder = GridTileCoder([-1.2, -0.07], [0.5, 0.07], [6, 6], 1, offsets=np.zeros((1, 2)))
    episodes = ref.record_random_episodes(MountainCar(), 3, 10, 80, seed=3)
    fast = ref.replay(SarsaLambda(3, coder.n_features, coder, alpha=0.2, gamma=0.95, lam=0.0,
                                  epsilon=0.1, seed=0), episodes)

    def cell(obs):  # the discretisation, written independently of the coder
        cx = min(max(math.floor((obs[0] + 1.2) / (1.7 / 6)), 0), 6)
        cv = min(max(math.floor((obs[1] + 0.07) / (0.14 / 6)), 0), 6)
        return cx * 7 + cv

    table: dict[tuple[int, int], float] = {}
    for ep in episodes:
        T = len(ep.actions)
        for t in range(T):
            s, a, r = cell(ep.observations[t]), ep.actions[t], ep.rewards[t]
            target = r
            if t < T - 1:
                target += 0.95 * table.get((cell(ep.observations[t + 1]), ep.actions[t + 1]), 0.0)
            q = table.get((s, a), 0.0)
            table[(s, a)] = q + 0.2 * (target - q)
    for (s, a), v in table.items():
        assert fast[a, s] == pytest.approx(v, abs=1e-12)
    assert np.count_nonzero(fast) == sum(1 for v in table.values() if v != 0.0)


def test_accumulating_trace_after_k_visits_is_the_geometric_sum():
    gl = 0.93 * 0.9
    agent = SarsaLambda(2, 8, Cells(8), alpha=0.01, gamma=0.93, lam=0.9, epsilon=0.0, seed=0,
                        traces="accumulating", zmin=0.0)
    agent.start(3, action=1)
    for k in range(2, 12):
        agent.step(-1.0, 3, action=1)
        assert agent.eligibility()[(1, 3)] == pytest.approx(sum(gl**i for i in range(k)))


def test_replacing_and_clearing_traces():
    agent = SarsaLambda(3, 8, Cells(8), alpha=0.01, gamma=1.0, lam=0.5, epsilon=0.0, seed=0,
                        traces="replacing-clear", zmin=0.0)
    agent.start(3, action=0)
    agent.step(0.0, 4, action=2)
    agent.step(0.0, 3, action=1)
    assert agent.eligibility() == pytest.approx({(2, 4): 0.5, (1, 3): 1.0})


@pytest.mark.parametrize("cls", list(AGENT_CLASSES.values()))
@pytest.mark.parametrize("bootstrap", [True, False])
def test_truncation_bootstraps_only_when_enabled(cls, bootstrap):
    traces = "dutch" if cls is TrueOnlineSarsaLambda else "replacing"
    agent = cls(2, 4, Cells(4), alpha=0.1, gamma=0.9, lam=0.0, epsilon=0.0, seed=0,
                traces=traces, bootstrap_on_truncation=bootstrap)
    agent.weights[:] = [[1.0, 2.0, 5.0, 0.0], [3.0, 4.0, 5.0, 0.0]]
    agent.start(0, action=0)
    agent.step(-1.0, 1, action=1)
    q_last = agent.weights[1, 1]
    agent.end(-1.0, observation=2)
    # δ = r + γQ(s', a') − Q_last (both actions of s' are worth 5; for Q(λ) and Peng's action
    # error the max), or r − Q_last without bootstrapping
    expected = -1.0 + (0.9 * 5.0 if bootstrap else 0.0) - q_last
    assert agent.last_td_error == pytest.approx(expected)


def test_greedy_ties_are_broken_at_random_and_reproducibly():
    def picks(seed):
        agent = SarsaLambda(4, 4, Cells(4), alpha=0.1, gamma=1, lam=0, epsilon=0.0, seed=seed)
        agent.weights[:, 0] = [1.0, 2.0, 2.0, 2.0]
        return [agent.greedy_action(0) for _ in range(600)]

    counts = Counter(picks(7))
    assert set(counts) == {1, 2, 3} and min(counts.values()) > 150
    assert picks(7) == picks(7) and picks(7) != picks(8)


def test_exploration_is_uniform_over_all_actions():
    agent = SarsaLambda(5, 4, Cells(4), alpha=0.1, gamma=1, lam=0, epsilon=1.0, seed=3)
    agent.set_learning(False, epsilon=1.0)
    counts = Counter(agent.start(0) for _ in range(2000))
    assert set(counts) == set(range(5)) and min(counts.values()) > 330


def test_learning_off_freezes_weights():
    c = mc_grid()
    agent = SarsaLambda(3, c.n_features, c, alpha=0.05, gamma=1.0, lam=0.9, epsilon=0.1, seed=1)
    run(agent, 2)
    before = agent.weights.copy()
    agent.set_learning(False)
    run(agent, 2)
    assert np.array_equal(before, agent.weights) and not agent.learning


def test_step_before_start_is_an_error():
    agent = SarsaLambda(2, 4, Cells(4), alpha=0.1, gamma=1, lam=0, epsilon=0)
    with pytest.raises(RuntimeError, match="start"):
        agent.step(0.0, 1)
    with pytest.raises(RuntimeError):
        agent.end(0.0)


def test_features_are_validated_at_episode_start():
    agent = SarsaLambda(2, 4, lambda obs: [obs, obs + 1], alpha=0.1, gamma=1, lam=0, epsilon=0)
    agent.start(1)  # a list is converted once and for all
    assert agent.step(0.0, 2) in (0, 1)
    bad = SarsaLambda(2, 4, lambda obs: np.array([7]), alpha=0.1, gamma=1, lam=0, epsilon=0)
    with pytest.raises(ValueError, match="out of range"):
        bad.start(0)
    with pytest.raises(ValueError):
        SarsaLambda(2, 4, Cells(4), alpha=0.1, gamma=1.5, lam=0, epsilon=0)
    with pytest.raises(ValueError):
        SarsaLambda(2, 4, Cells(4), alpha=0.1, gamma=1, lam=0, epsilon=0, traces="dutch")
    with pytest.raises(ValueError):
        SarsaLambda(2, 4, Cells(4), alpha=0.1, gamma=1, lam=0, epsilon=0).start(0, action=2)


def test_weights_layout_and_q():
    agent = SarsaLambda(3, 5, lambda o: np.array([0, 2]), alpha=0.1, gamma=1, lam=0, epsilon=0)
    assert agent.weights.shape == (3, 5)
    agent.weights[1, 2] = 4.0
    agent.weights = np.arange(15.0).reshape(3, 5)
    assert agent.q(None).tolist() == [0 + 2, 5 + 7, 10 + 12]
    assert agent.q_values(None).tolist() == agent.q(None).tolist()


def test_make_agent_names_and_step_size_conventions():
    c = mc_grid()
    a = make_agent("sarsa", 3, None, c, alpha_total=0.5, gamma=1, lam=0.9, epsilon=0.1)
    assert isinstance(a, SarsaLambda) and a.alpha == 0.5 / 8 and a.n_weights == c.n_features
    assert isinstance(make_agent("Watkins", 3, None, c, alpha=0.01, gamma=1, lam=0.9,
                                 epsilon=0.1), WatkinsQLambda)
    assert isinstance(make_agent("true-online-sarsa", 3, None, c, alpha=0.01, gamma=1, lam=0.9,
                                 epsilon=0.1), TrueOnlineSarsaLambda)
    for name in ("naive", "peng_q_lambda"):
        make_agent(name, 3, None, c, alpha=0.01, gamma=1, lam=0.9, epsilon=0.1)
    with pytest.raises(ValueError, match="unknown"):
        make_agent("dqn", 3, None, c, alpha=0.01, gamma=1, lam=0.9, epsilon=0.1)
    with pytest.raises(ValueError, match="exactly one"):
        make_agent("sarsa", 3, None, c, alpha=0.01, alpha_total=0.1, gamma=1, lam=0, epsilon=0)


def test_zmin_cut_off_bounds_the_live_traces():
    # γλ = 0.837 and zmin = 0.01: each trace survives at most 26 decays, so <= 26·n + n live
    c = GridTileCoder([0, 0, -1.6, -1.6], [1.5, 1.5, 1.6, 1.6], [8, 8, 10, 10], 8, seed=1)
    agent = SarsaLambda(19, c.n_features, c, alpha=0.01, gamma=0.93, lam=0.9, epsilon=0.1,
                        seed=0)
    rng = np.random.default_rng(0)
    agent.start(rng.uniform([0, 0, -1.6, -1.6], [1.5, 1.5, 1.6, 1.6]))
    peak = 0
    for _ in range(300):
        agent.step(-1.0, rng.uniform([0, 0, -1.6, -1.6], [1.5, 1.5, 1.6, 1.6]))
        peak = max(peak, agent.n_traces)
        assert min(agent.eligibility().values()) >= 0.01
    assert 200 <= peak <= 27 * 8


def test_trace_capacity_raises_zmin():
    c = GridTileCoder([0, 0], [1, 1], [8, 8], 8, seed=1)
    agent = SarsaLambda(4, c.n_features, c, alpha=0.01, gamma=0.99, lam=0.99, epsilon=0.5,
                        seed=0, trace_capacity=100)
    rng = np.random.default_rng(1)
    agent.start(rng.random(2))
    for _ in range(100):
        agent.step(-1.0, rng.random(2))
        assert agent.n_traces <= 100
    assert agent.zmin_raises > 0 and agent.zmin > 0.01


def test_smdp_discount_keyword():
    agent = SarsaLambda(1, 3, Cells(3), alpha=0.5, gamma=0.9, lam=0.0, epsilon=0.0, seed=0)
    agent.weights[0, 1] = 2.0
    agent.start(0)
    agent.step(1.0, 1, discount=0.9**3)
    assert agent.last_td_error == pytest.approx(1.0 + 0.729 * 2.0)
