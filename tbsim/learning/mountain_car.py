"""Mountain Car exactly as in Sutton & Barto §10.1 (Example 10.1), for validating the learners.

This is **not** Gymnasium's ``MountainCar-v0`` (which clips x at 0.6, needs v >= 0 at the goal,
resets the velocity at the wall only when v < 0 and truncates at 200 steps)::

    reset:  x ~ U[-0.6, -0.4),  v = 0
    step(A), A in {-1, 0, +1} (action index 0, 1, 2):
        v <- clip(v + 0.001*A - 0.0025*cos(3*x), -0.07, 0.07)     # old position
        x <- clip(x + v, -1.2, 0.5)                                 # new velocity
        if x == -1.2: v <- 0                                        # left wall
        reward -1 every step; terminal when x reaches 0.5; gamma = 1; no time limit

:func:`mountain_car_coder` is the book's tiles3 set-up and :func:`sarsa_mountain_car_runs` the
reference experiment of spec §5.3 (Sarsa(0), 8 tilings, ε = 0, W0 = 0).
"""

from __future__ import annotations

from math import cos
from typing import Any

import numpy as np

from tbsim.learning.episodes import run_episode
from tbsim.learning.sarsa import SarsaLambda
from tbsim.learning.tiles3 import Tiles3Coder

__all__ = ["MountainCar", "mountain_car_coder", "sarsa_mountain_car_runs"]

X_MIN, X_MAX = -1.2, 0.5
V_MIN, V_MAX = -0.07, 0.07


class MountainCar:
    """S&B Mountain Car with a Gymnasium-like ``reset``/``step``; observations are ``(x, v)``.

    ``max_episode_steps`` (default None, as in the book) truncates episodes; keep it None for the
    reference numbers.
    """

    #: throttle of each action index
    THROTTLE = (-1, 0, 1)
    n_actions = 3
    observation_low = (X_MIN, V_MIN)
    observation_high = (X_MAX, V_MAX)

    def __init__(self, seed: int | None = None, max_episode_steps: int | None = None) -> None:
        self.np_random = np.random.default_rng(seed)
        self.max_episode_steps = max_episode_steps
        self.position = -0.5
        self.velocity = 0.0
        self.elapsed = 0

    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None
              ) -> tuple[tuple[float, float], dict[str, Any]]:
        """Start an episode at x ~ U[-0.6, -0.4), v = 0 (``seed`` re-seeds the generator)."""
        if seed is not None:
            self.np_random = np.random.default_rng(seed)
        self.position = float(self.np_random.uniform(-0.6, -0.4))
        self.velocity = 0.0
        self.elapsed = 0
        return (self.position, self.velocity), {}

    def step(self, action: int) -> tuple[tuple[float, float], float, bool, bool, dict[str, Any]]:
        throttle = self.THROTTLE[action]
        x = self.position
        v = self.velocity + 0.001 * throttle - 0.0025 * cos(3.0 * x)
        v = V_MIN if v < V_MIN else V_MAX if v > V_MAX else v
        x = x + v
        if x <= X_MIN:
            x, v = X_MIN, 0.0
        elif x > X_MAX:
            x = X_MAX
        self.position, self.velocity = x, v
        self.elapsed += 1
        terminated = x >= X_MAX
        truncated = (not terminated and self.max_episode_steps is not None
                     and self.elapsed >= self.max_episode_steps)
        return (x, v), -1.0, terminated, truncated, {}


def mountain_car_coder(num_tilings: int = 8, iht_size: int = 4096, tiles_per_dim: int = 8
                       ) -> Tiles3Coder:
    """The book's coder: tiles3 on ``[8·x/1.7, 8·v/0.14]`` with an IHT of 4096 (§10.1 footnote).

    The book passes the action as an extra int; here the action selects the weight row instead,
    which is the same encoding with different (and fewer) IHT entries.
    """
    return Tiles3Coder(
        num_tilings,
        (tiles_per_dim / (X_MAX - X_MIN), tiles_per_dim / (V_MAX - V_MIN)),
        iht_size=iht_size,
    )


def sarsa_mountain_car_runs(alpha_total: float, *, runs: int = 30, episodes: int = 50,
                            seed: int = 0, num_tilings: int = 8, lam: float = 0.0,
                            traces: str = "replacing", max_steps: int = 10_000) -> np.ndarray:
    """Steps per episode, shape ``(runs, episodes)``, of Sarsa on Mountain Car (spec §5.3).

    Run ``r`` uses a fresh IHT, agent seed ``(seed, r, 0)`` and environment seed ``(seed, r, 1)``.
    ``max_steps`` is a safety cap that must never bind: if it does, RuntimeError is raised.
    """
    out = np.zeros((runs, episodes), dtype=np.int64)
    for r in range(runs):
        coder = mountain_car_coder(num_tilings)
        agent = SarsaLambda(
            MountainCar.n_actions, coder.n_features, coder,
            alpha=alpha_total / num_tilings, gamma=1.0, lam=lam, epsilon=0.0,
            seed=np.random.SeedSequence([seed, r, 0]), traces=traces,
        )
        env = MountainCar(seed=np.random.SeedSequence([seed, r, 1]).generate_state(1)[0])
        for e in range(episodes):
            result = run_episode(env, agent, max_steps=max_steps)
            if result.capped:
                raise RuntimeError(f"run {r} episode {e} hit the {max_steps}-step safety cap")
            out[r, e] = result.steps
        if coder.iht.overfull_count:
            raise RuntimeError(f"run {r}: the IHT overflowed ({coder.iht.overfull_count} times)")
    return out
