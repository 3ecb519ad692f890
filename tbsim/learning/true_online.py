"""True online Sarsa(λ) with dutch traces (S&B §12.7 second box; van Seijen et al. 2016).

With binary features, ``x = F(s, a)`` (the state's features in action ``a``'s row) and the features
of a terminal state all zero, each step is::

    a' ε-greedy from Q(s', ·)  (before the update);  x' = F(s', a')
    Q = w·x (current weights);  Q' = w·x';  δ = r + γQ' − Q
    c = Σ_{i∈x} z_i;  z *= γλ;  z_i += 1 − αγλ·c for i in x        (dutch trace)
    w += α(δ + Q − Q_old)·z;  w_i −= α(Q − Q_old) for i in x
    Q_old = Q';  x = x'

It reproduces the online λ-return algorithm exactly and costs about 50% more than Sarsa(λ). The
step size is per weight; keep ``alpha * num_tilings`` at or below about 1.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from tbsim.learning.agent_base import LinearAgent

__all__ = ["TrueOnlineSarsaLambda"]


class TrueOnlineSarsaLambda(LinearAgent):
    """True online Sarsa(λ); ``traces`` is always ``"dutch"``."""

    algorithm = "true_online_sarsa_lambda"
    allowed_traces = ("dutch",)

    def __init__(self, *args: Any, traces: str = "dutch", **kwargs: Any) -> None:
        super().__init__(*args, traces=traces, **kwargs)
        self._traces.signed = True  # dutch traces may go negative when α·n is large
        self._q_old = 0.0

    def start(self, observation: Any, *, action: int | None = None) -> int:
        self._traces.clear()
        x = self._checked_features(observation)
        values = self._values(x)
        a = self._choose(values) if action is None else self._checked_action(action)
        self._x, self._a = x, a
        self._q_old = 0.0
        self._in_episode = True
        return a

    def _dutch_update(self, reward: float, q_next: float, g: float) -> None:
        flats = self._x * self.n_actions + self._a
        q_now = self._q_sa(self._x, self._a)
        delta = reward + g * q_next - q_now
        self.last_td_error = delta
        tr = self._traces
        gl = g * self.lam
        c = tr.sum_over(flats.tolist()) if gl != 0.0 else 0.0
        tr.decay(gl, self.zmin)
        tr.add_many(flats.tolist(), 1.0 - self.alpha * gl * c)
        tr.add_to(self._wf, self.alpha * (delta + q_now - self._q_old))
        np.subtract.at(self._wf, flats, self.alpha * (q_now - self._q_old))
        self._q_old = q_next
        self.steps += 1

    def step(
        self,
        reward: float,
        observation: Any,
        *,
        discount: float | None = None,
        action: int | None = None,
    ) -> int:
        if not self._in_episode:
            self._require_episode("step")
        x_next = self._features(observation)
        values = self._values(x_next)
        a_next = self._choose(values) if action is None else self._checked_action(action)
        if self._learning:
            g = self.gamma if discount is None else discount
            self._dutch_update(reward, values[a_next], g)
            if self.trace_capacity is not None and len(self._traces) > self.trace_capacity:
                self._enforce_capacity()
        self._x, self._a = x_next, a_next
        return a_next

    def end(self, reward: float, observation: Any = None, *, discount: float | None = None) -> None:
        if not self._in_episode:
            self._require_episode("end")
        if self._learning:
            g = self.gamma if discount is None else discount
            q_next = 0.0  # terminal: the features of a terminal state are zero
            if observation is not None and self.bootstrap_on_truncation:
                values = self._values(self._features(observation))
                q_next = values[self._choose(values)]
            self._dutch_update(reward, q_next, g)
        self._traces.clear()
        self._in_episode = False
        self._x = None
        self._q_old = 0.0
        self.episodes += 1

    def _episode_state(self) -> dict[str, Any]:
        return {**super()._episode_state(), "q_old": self._q_old}

    def _restore_episode_state(self, state: dict[str, Any]) -> None:
        super()._restore_episode_state(state)
        self._q_old = float(state["q_old"])
