"""Slow, dense reference implementations in Sutton & Barto's orderings, for checking the agents.

Each function replays recorded episodes (open loop: the recorded actions are taken whatever the
learner thinks) with full-size weight and trace arrays, literally as in the book's boxes:

* :func:`book_sarsa_lambda` — S&B §12.7 "Sarsa(λ) with binary features" (and S&B-1 Fig. 8.8's
  clearing option): mark at the top of the loop, δ from the current weights;
* :func:`book_q_lambda` — S&B-1 Fig. 7.14 lifted to features: Watkins's (cut) or naive (no cut);
* :func:`one_step_sarsa`, :func:`one_step_q_learning` — plain semi-gradient one-step methods;
* :func:`dense_true_online_sarsa` — S&B §12.7 second box with full feature vectors;
* :func:`dense_peng_q_lambda` — spec §2.7 with a dense trace array.

:func:`book_sarsa_lambda_closed_loop` runs the book's Sarsa(λ) on an environment with ε-greedy
choices drawn exactly as the agents draw them, for the closed-loop identity test. Weights are
returned as ``(n_actions, n_weights)`` arrays, like ``agent.weights``.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from tbsim.learning.policy import epsilon_greedy

__all__ = [
    "RecordedEpisode",
    "record_random_episodes",
    "replay",
    "book_sarsa_lambda",
    "book_q_lambda",
    "one_step_sarsa",
    "one_step_q_learning",
    "dense_true_online_sarsa",
    "dense_peng_q_lambda",
    "book_sarsa_lambda_closed_loop",
]

Features = Callable[[Any], np.ndarray]


@dataclass
class RecordedEpisode:
    """Observations s_0..s_T, actions a_0..a_{T-1}, rewards r_1..r_T. Replays end it as terminal."""

    observations: list[Any] = field(default_factory=list)
    actions: list[int] = field(default_factory=list)
    rewards: list[float] = field(default_factory=list)


def record_random_episodes(env: Any, n_actions: int, n_episodes: int, max_steps: int,
                           seed: int) -> list[RecordedEpisode]:
    """Episodes under a uniformly random behaviour, each cut at ``max_steps`` transitions."""
    rng = np.random.default_rng(seed)
    episodes = []
    for e in range(n_episodes):
        obs, _ = env.reset(seed=int(rng.integers(2**31)))
        ep = RecordedEpisode([obs])
        for _ in range(max_steps):
            a = int(rng.integers(n_actions))
            obs, r, terminated, _truncated, _ = env.step(a)
            ep.actions.append(a)
            ep.rewards.append(float(r))
            ep.observations.append(obs)
            if terminated:
                break
        episodes.append(ep)
    return episodes


def replay(agent: Any, episodes: Sequence[RecordedEpisode]) -> np.ndarray:
    """Drive a fast agent open-loop through ``episodes``; returns a copy of its weights."""
    for ep in episodes:
        agent.start(ep.observations[0], action=ep.actions[0])
        for t in range(1, len(ep.actions)):
            agent.step(ep.rewards[t - 1], ep.observations[t], action=ep.actions[t])
        agent.end(ep.rewards[-1])
    return agent.weights.copy()


def _q(W: np.ndarray, x: np.ndarray, a: int) -> float:
    """Q(s, a) = Σ_j W[j, a], summed left to right like the agents (same rounding)."""
    return sum(W[x, a].tolist())


def _mark(z: np.ndarray, a: int, x: np.ndarray, traces: str) -> None:
    if traces == "accumulating":
        np.add.at(z[:, a], x, 1.0)
    else:
        if traces == "replacing-clear":
            z[x, :] = 0.0
        z[x, a] = 1.0


def book_sarsa_lambda(episodes: Sequence[RecordedEpisode], features: Features, n_actions: int,
                      n_weights: int, *, alpha: float, gamma: float, lam: float,
                      traces: str = "replacing") -> np.ndarray:
    """Sarsa(λ) in the book's ordering (spec §2.3), dense. ``traces="none"`` means λ = 0."""
    if traces == "none":
        lam, traces = 0.0, "replacing"
    W = np.zeros((n_weights, n_actions))
    for ep in episodes:
        z = np.zeros_like(W)
        xs = [features(o) for o in ep.observations]
        T = len(ep.actions)
        for t in range(T):
            x, a, r = xs[t], ep.actions[t], ep.rewards[t]
            delta = r - _q(W, x, a)
            _mark(z, a, x, traces)
            if t == T - 1:
                W += (alpha * delta) * z
                break
            x2, a2 = xs[t + 1], ep.actions[t + 1]
            delta += gamma * W[x2].sum(axis=0)[a2]  # A' chosen before this step's update
            W += (alpha * delta) * z
            z *= gamma * lam
    return W.T.copy()


def book_q_lambda(episodes: Sequence[RecordedEpisode], features: Features, n_actions: int,
                  n_weights: int, *, alpha: float, gamma: float, lam: float,
                  traces: str = "replacing", watkins: bool = True) -> np.ndarray:
    """Watkins's (``watkins=True``) or naive Q(λ), S&B-1 Fig. 7.14 lifted to features, dense."""
    W = np.zeros((n_weights, n_actions))
    for ep in episodes:
        z = np.zeros_like(W)
        xs = [features(o) for o in ep.observations]
        T = len(ep.actions)
        for t in range(T):
            x, a, r = xs[t], ep.actions[t], ep.rewards[t]
            delta = r - _q(W, x, a)
            _mark(z, a, x, traces)
            if t == T - 1:
                W += (alpha * delta) * z
                break
            q2 = W[xs[t + 1]].sum(axis=0)
            qmax = q2.max()
            delta += gamma * qmax
            W += (alpha * delta) * z
            if watkins and q2[ep.actions[t + 1]] != qmax:  # a' ties for the max: greedy
                z[:] = 0.0
            else:
                z *= gamma * lam
    return W.T.copy()


def _one_step(episodes: Sequence[RecordedEpisode], features: Features, n_actions: int,
              n_weights: int, alpha: float, gamma: float, use_max: bool) -> np.ndarray:
    W = np.zeros((n_weights, n_actions))
    for ep in episodes:
        xs = [features(o) for o in ep.observations]
        T = len(ep.actions)
        for t in range(T):
            x, a, r = xs[t], ep.actions[t], ep.rewards[t]
            target = r
            if t < T - 1:
                q2 = W[xs[t + 1]].sum(axis=0)
                target += gamma * (q2.max() if use_max else q2[ep.actions[t + 1]])
            delta = target - _q(W, x, a)
            np.add.at(W[:, a], x, alpha * delta)
    return W.T.copy()


def one_step_sarsa(episodes: Sequence[RecordedEpisode], features: Features, n_actions: int,
                   n_weights: int, *, alpha: float, gamma: float) -> np.ndarray:
    """Semi-gradient one-step Sarsa: w[F(s,a)] += α(r + γQ(s',a') − Q(s,a))."""
    return _one_step(episodes, features, n_actions, n_weights, alpha, gamma, use_max=False)


def one_step_q_learning(episodes: Sequence[RecordedEpisode], features: Features, n_actions: int,
                        n_weights: int, *, alpha: float, gamma: float) -> np.ndarray:
    """Semi-gradient one-step Q-learning: w[F(s,a)] += α(r + γ max_b Q(s',b) − Q(s,a))."""
    return _one_step(episodes, features, n_actions, n_weights, alpha, gamma, use_max=True)


def dense_true_online_sarsa(episodes: Sequence[RecordedEpisode], features: Features,
                            n_actions: int, n_weights: int, *, alpha: float, gamma: float,
                            lam: float) -> np.ndarray:
    """True online Sarsa(λ), S&B §12.7 box, with dense binary feature vectors of size D·A."""
    size = n_weights * n_actions
    w = np.zeros(size)

    def phi(obs: Any, a: int) -> np.ndarray:
        v = np.zeros(size)
        np.add.at(v, features(obs) * n_actions + a, 1.0)
        return v

    for ep in episodes:
        z = np.zeros(size)
        q_old = 0.0
        x = phi(ep.observations[0], ep.actions[0])
        T = len(ep.actions)
        for t in range(T):
            r = ep.rewards[t]
            x2 = np.zeros(size) if t == T - 1 else phi(ep.observations[t + 1], ep.actions[t + 1])
            q = float(w @ x)
            q2 = float(w @ x2)
            delta = r + gamma * q2 - q
            z = gamma * lam * z + (1.0 - alpha * gamma * lam * float(z @ x)) * x
            w += alpha * (delta + q - q_old) * z - alpha * (q - q_old) * x
            q_old = q2
            x = x2
    return w.reshape(n_weights, n_actions).T.copy()


def dense_peng_q_lambda(episodes: Sequence[RecordedEpisode], features: Features, n_actions: int,
                        n_weights: int, *, alpha: float, gamma: float, lam: float,
                        traces: str = "replacing") -> np.ndarray:
    """Peng's Q(λ) as in spec §2.7 with a dense trace array."""
    W = np.zeros((n_weights, n_actions))
    for ep in episodes:
        y = np.zeros_like(W)
        xs = [features(o) for o in ep.observations]
        T = len(ep.actions)
        for t in range(T):
            x, a, r = xs[t], ep.actions[t], ep.rewards[t]
            v2 = 0.0 if t == T - 1 else float(W[xs[t + 1]].sum(axis=0).max())
            q = W[x].sum(axis=0)
            e = r + gamma * v2 - q.max()
            e_action = r + gamma * v2 - q[a]
            y *= gamma * lam
            W += (alpha * e) * y
            np.add.at(W[:, a], x, alpha * e_action)
            _mark(y, a, x, traces)
    return W.T.copy()


def book_sarsa_lambda_closed_loop(env: Any, features: Features, n_actions: int, n_weights: int,
                                  *, alpha: float, gamma: float, lam: float, epsilon: float,
                                  traces: str, seed: Any, episodes: int, env_seed: int,
                                  max_steps: int) -> tuple[list[list[int]], np.ndarray]:
    """The book's Sarsa(λ) acting ε-greedily on ``env``; returns (actions per episode, weights).

    Uses :func:`epsilon_greedy` with a generator seeded like the agent's, so that an agent with the
    same seed makes the same draws in the same order. Episodes are cut at ``max_steps`` and then
    treated as terminal (as ``replay`` does).
    """
    uniform = np.random.default_rng(seed).random
    W = np.zeros((n_weights, n_actions))
    all_actions = []
    for e in range(episodes):
        obs, _ = env.reset(seed=env_seed + e)
        z = np.zeros_like(W)
        x = features(obs)
        a = epsilon_greedy(W[x].sum(axis=0).tolist(), epsilon, uniform)
        acts = [a]
        for t in range(max_steps):
            obs, r, terminated, _trunc, _ = env.step(a)
            delta = r - _q(W, x, a)
            _mark(z, a, x, traces)
            if terminated or t == max_steps - 1:
                W += (alpha * delta) * z
                break
            x2 = features(obs)
            q2 = W[x2].sum(axis=0).tolist()
            a2 = epsilon_greedy(q2, epsilon, uniform)
            delta += gamma * q2[a2]
            W += (alpha * delta) * z
            z *= gamma * lam
            x, a = x2, a2
            acts.append(a)
        all_actions.append(acts)
    return all_actions, W.T.copy()
