"""Exact identities of spec §5.4 (and the λ = 0 reductions of §5.5).

One recorded trajectory — Mountain Car under a fixed random behaviour, with γ ≠ 1 and λ = 0.9 so
that γ and overlapping traces are exercised — is replayed open-loop through the fast agents (the
paper's orderings, sparse traces) and through dense implementations of the book's boxes.
"""

import numpy as np
import pytest

from tbsim.learning import (
    GridTileCoder,
    MountainCar,
    NaiveQLambda,
    PengQLambda,
    SarsaLambda,
    TrueOnlineSarsaLambda,
    WatkinsQLambda,
    mountain_car_coder,
)
from tbsim.learning import reference as ref

GAMMA, LAM = 0.93, 0.9
ALPHA = 0.3 / 8


def grid_coder():
    return GridTileCoder([-1.2, -0.07], [0.5, 0.07], [8, 8], 8, seed=5)


@pytest.fixture(scope="module")
def episodes():
    return ref.record_random_episodes(MountainCar(), 3, n_episodes=20, max_steps=100, seed=11)


def close(a, b, rel=1e-12):
    scale = max(1.0, float(np.abs(a).max()), float(np.abs(b).max()))
    return float(np.abs(a - b).max()) <= rel * scale


def agent(cls, coder, **kw):
    kw = {"alpha": ALPHA, "gamma": GAMMA, "lam": LAM, "epsilon": 0.1, "seed": 0, "zmin": 0.0,
          **kw}
    return cls(3, coder.n_features, coder, **kw)


@pytest.mark.parametrize("traces", ["accumulating", "replacing", "replacing-clear"])
def test_paper_sarsa_equals_book_sarsa_open_loop(episodes, traces):
    coder = grid_coder()
    fast = ref.replay(agent(SarsaLambda, coder, traces=traces), episodes)
    book = ref.book_sarsa_lambda(episodes, coder, 3, coder.n_features, alpha=ALPHA, gamma=GAMMA,
                                 lam=LAM, traces=traces)
    assert np.abs(book).max() > 1.0  # learning happened
    assert close(fast, book)


def test_paper_sarsa_equals_book_sarsa_with_tiles3(episodes):
    coder = mountain_car_coder()
    fast = ref.replay(agent(SarsaLambda, coder, traces="replacing"), episodes)
    book = ref.book_sarsa_lambda(episodes, coder, 3, coder.n_features, alpha=ALPHA, gamma=GAMMA,
                                 lam=LAM, traces="replacing")
    assert coder.iht.overfull_count == 0
    assert close(fast, book)


@pytest.mark.parametrize("traces", ["accumulating", "replacing"])
def test_stale_q_last_breaks_the_identity(episodes, traces):
    coder = grid_coder()
    stale = ref.replay(agent(SarsaLambda, coder, traces=traces, stale_q_last=True), episodes)
    book = ref.book_sarsa_lambda(episodes, coder, 3, coder.n_features, alpha=ALPHA, gamma=GAMMA,
                                 lam=LAM, traces=traces)
    assert np.abs(stale - book).max() > 1e-3 * np.abs(book).max()


@pytest.mark.parametrize("cls,watkins", [(WatkinsQLambda, True), (NaiveQLambda, False)])
@pytest.mark.parametrize("traces", ["accumulating", "replacing"])
def test_paper_q_lambda_equals_book_q_lambda(episodes, cls, watkins, traces):
    coder = grid_coder()
    fast = ref.replay(agent(cls, coder, traces=traces), episodes)
    book = ref.book_q_lambda(episodes, coder, 3, coder.n_features, alpha=ALPHA, gamma=GAMMA,
                             lam=LAM, traces=traces, watkins=watkins)
    assert close(fast, book)


def test_watkins_and_naive_differ_on_random_behaviour(episodes):
    coder = grid_coder()
    w = ref.replay(agent(WatkinsQLambda, coder), episodes)
    n = ref.replay(agent(NaiveQLambda, coder), episodes)
    assert not close(w, n, rel=1e-6)


def test_true_online_sarsa_equals_the_dense_box(episodes):
    coder = grid_coder()
    fast = ref.replay(agent(TrueOnlineSarsaLambda, coder), episodes)
    dense = ref.dense_true_online_sarsa(episodes, coder, 3, coder.n_features, alpha=ALPHA,
                                        gamma=GAMMA, lam=LAM)
    assert close(fast, dense)


@pytest.mark.parametrize("traces", ["accumulating", "replacing"])
def test_peng_equals_its_dense_form(episodes, traces):
    coder = grid_coder()
    fast = ref.replay(agent(PengQLambda, coder, traces=traces), episodes)
    dense = ref.dense_peng_q_lambda(episodes, coder, 3, coder.n_features, alpha=ALPHA,
                                    gamma=GAMMA, lam=LAM, traces=traces)
    assert close(fast, dense)


def test_closed_loop_paper_sarsa_matches_book_actions_and_weights():
    coder = grid_coder()
    kw = dict(alpha=ALPHA, gamma=GAMMA, lam=LAM, epsilon=0.1)
    book_actions, book_w = ref.book_sarsa_lambda_closed_loop(
        MountainCar(), coder, 3, coder.n_features, traces="replacing", seed=21, episodes=8,
        env_seed=100, max_steps=300, **kw)
    fast = SarsaLambda(3, coder.n_features, coder, seed=21, zmin=0.0, traces="replacing", **kw)
    env = MountainCar()
    fast_actions = []
    for e in range(8):
        obs, _ = env.reset(seed=100 + e)
        a = fast.start(obs)
        acts = [a]
        for t in range(300):
            obs, r, terminated, _, _ = env.step(a)
            if terminated or t == 299:
                fast.end(r)
                break
            a = fast.step(r, obs)
            acts.append(a)
        fast_actions.append(acts)
    assert fast_actions == book_actions
    assert close(fast.weights, book_w)


# -- λ = 0 reductions -----------------------------------------------------------------------------

@pytest.mark.parametrize("traces", ["accumulating", "replacing", "replacing-clear", "none"])
def test_every_sarsa_trace_type_at_lambda_zero_is_one_step_sarsa(episodes, traces):
    coder = grid_coder()
    lam = 0.9 if traces == "none" else 0.0  # "none" forces λ = 0 whatever is configured
    fast = ref.replay(agent(SarsaLambda, coder, traces=traces, lam=lam), episodes)
    one = ref.one_step_sarsa(episodes, coder, 3, coder.n_features, alpha=ALPHA, gamma=GAMMA)
    assert np.array_equal(fast, one)  # same arithmetic, so bit-identical


def test_true_online_sarsa_at_lambda_zero_is_one_step_sarsa(episodes):
    coder = grid_coder()
    fast = ref.replay(agent(TrueOnlineSarsaLambda, coder, lam=0.0), episodes)
    one = ref.one_step_sarsa(episodes, coder, 3, coder.n_features, alpha=ALPHA, gamma=GAMMA)
    assert close(fast, one)


@pytest.mark.parametrize("cls", [WatkinsQLambda, NaiveQLambda, PengQLambda])
def test_q_lambda_variants_at_lambda_zero_are_one_step_q_learning(episodes, cls):
    coder = grid_coder()
    fast = ref.replay(agent(cls, coder, lam=0.0), episodes)
    one = ref.one_step_q_learning(episodes, coder, 3, coder.n_features, alpha=ALPHA, gamma=GAMMA)
    assert close(fast, one)
