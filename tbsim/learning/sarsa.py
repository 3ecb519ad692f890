"""Sarsa(λ) in the paper's ordering (Leng & Lim Fig. 5, corrected as in spec §2.2).

Per step, with ``x'`` the new state's features and ``q'`` its action values *before* the update::

    δ = r + γ·q'[a'] − Q_last          a' ε-greedy from q'
    w += α·δ·z;  z *= γλ (drop |z| < zmin);  mark F(s', a')
    Q_last = Q(s', a') recomputed from the updated weights

Recomputing ``Q_last`` (errata item 3, Keepaway's "redo because weights changed") makes this
ordering produce the same weights as Sutton & Barto's §12.7 box (spec §2.4); tests check it.
``stale_q_last=True`` keeps the value from before the update, the literal reading of Fig. 5, for
studies only: it is *not* Sarsa(λ) once traces overlap.
"""

from __future__ import annotations

from typing import Any

from tbsim.learning.agent_base import LinearAgent
from tbsim.learning.rows import SARSA

__all__ = ["SarsaLambda", "PaperOrderingAgent"]


class PaperOrderingAgent(LinearAgent):
    """Shared start/end of the agents that carry ``Q_last`` between steps (Figs 5 and 8)."""

    def __init__(self, *args: Any, stale_q_last: bool = False, **kwargs: Any) -> None:
        super().__init__(*args, **kwargs)
        self.stale_q_last = bool(stale_q_last)

    def hyperparameters(self) -> dict[str, Any]:
        return {**super().hyperparameters(), "stale_q_last": self.stale_q_last}

    def start(self, observation: Any, *, action: int | None = None) -> int:
        """First observation of an episode: clear the traces, choose, mark F(s0, a)."""
        self._traces.clear()
        x = self._checked_features(observation)
        values = self._values(x)
        a = self._choose(values) if action is None else self._checked_action(action)
        if self._learning:
            self._q_last = self._mark(a, x)
        self._x, self._a = x, a
        self._in_episode = True
        return a

    def end(self, reward: float, observation: Any = None, *, discount: float | None = None) -> None:
        """Last reward of an episode. ``observation=None``: true terminal, δ = r − Q_last.
        Otherwise a truncation: with ``bootstrap_on_truncation``, δ = r + γ·target(s') − Q_last."""
        if not self._in_episode:
            self._require_episode("end")
        if self._learning:
            delta = reward - self._q_last
            if observation is not None and self.bootstrap_on_truncation:
                g = self.gamma if discount is None else discount
                values = self._values(self._features(observation))
                delta += g * self._truncation_target(values)
            self.last_td_error = delta
            self._update(delta)
            self.steps += 1
        self._traces.clear()
        self._in_episode = False
        self._x = None
        self.episodes += 1

    def _truncation_target(self, values: list[float]) -> float:
        raise NotImplementedError

    def _fused_step(self, mode: int, reward: float, x: Any, discount: float | None) -> int:
        """The compiled build's learning step in one call (:meth:`WeightRows.td_step`): the
        same values, draws and updates as the subclass's ``step`` with ``action=None``."""
        g = self.gamma if discount is None else discount
        rows = self._rows
        tr = self._traces
        a = rows.td_step(tr, x.tolist(), reward, g, g * self.lam, self.zmin, self.alpha,
                         self.epsilon, self._uniform, self._q_last, mode, self._accumulate)
        self.last_td_error = rows.delta
        if self.trace_capacity is not None and len(tr) > self.trace_capacity:
            self._enforce_capacity()
        self._q_last = rows.value_a if self.stale_q_last else rows.q_new
        self.steps += 1
        self._x, self._a = x, a
        return a


class SarsaLambda(PaperOrderingAgent):
    """On-policy Sarsa(λ) with ``traces`` = accumulating | replacing | replacing-clear | none."""

    algorithm = "sarsa_lambda"

    def step(
        self,
        reward: float,
        observation: Any,
        *,
        discount: float | None = None,
        action: int | None = None,
    ) -> int:
        """Reward for the previous action and the new observation -> the next action."""
        if not self._in_episode:
            self._require_episode("step")
        x = self._features(observation)
        if self._fused and action is None and self._learning:
            return self._fused_step(SARSA, reward, x, discount)
        values = self._values(x)
        a = self._choose(values) if action is None else self._checked_action(action)
        if self._learning:
            g = self.gamma if discount is None else discount
            delta = reward + g * values[a] - self._q_last
            self.last_td_error = delta
            tr = self._traces
            tr.add_to(self._wf, self.alpha * delta)
            tr.decay(g * self.lam, self.zmin)
            q_new = self._mark(a, x)  # Q(s', a') recomputed from the updated weights
            self._q_last = values[a] if self.stale_q_last else q_new
            self.steps += 1
        self._x, self._a = x, a
        return a

    def _truncation_target(self, values: list[float]) -> float:
        return values[self._choose(values)]  # a' drawn ε-greedily at s'
