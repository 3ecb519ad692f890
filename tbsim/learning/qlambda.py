"""Q(λ) control: Watkins's and naive (Leng & Lim Fig. 8, corrected as in spec §2.5) and Peng's
(spec §2.7, experimental).

Watkins's and naive Q(λ), per step, with ``q'`` the new state's values *before* the update::

    δ = r + γ·max q' − Q_last          a' ε-greedy from q'
    w += α·δ·z
    Watkins: if q'[a'] < max q' (a' not greedy; ties count as greedy): z = ∅   else z *= γλ
    naive:   z *= γλ (never cut)
    mark F(s', a');  Q_last = Q(s', a') recomputed       (a' is the action executed, errata 4)

``cut_on="post_update"`` gives S&B-1 Fig. 8.9's variant instead: a' is chosen, and the cut decided,
from the values *after* the update. It is a different algorithm; never mix the two in comparisons.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from tbsim.learning.agent_base import LinearAgent
from tbsim.learning.rows import NAIVE, WATKINS
from tbsim.learning.sarsa import PaperOrderingAgent

__all__ = ["WatkinsQLambda", "NaiveQLambda", "PengQLambda"]

CUT_MODES = ("pre_update", "post_update")


class WatkinsQLambda(PaperOrderingAgent):
    """Watkins's Q(λ): traces are cut to zero after every non-greedy action."""

    algorithm = "watkins_q_lambda"
    cuts_traces = True

    def __init__(self, *args: Any, cut_on: str = "pre_update", **kwargs: Any) -> None:
        super().__init__(*args, **kwargs)
        if cut_on not in CUT_MODES:
            raise ValueError(f"cut_on must be one of {CUT_MODES}, got {cut_on!r}")
        self.cut_on = cut_on

    def hyperparameters(self) -> dict[str, Any]:
        return {**super().hyperparameters(), "cut_on": self.cut_on}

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
        if self._fused and action is None and self._learning and not (
                self.cut_on == "post_update" and self.cuts_traces):
            return self._fused_step(WATKINS if self.cuts_traces else NAIVE, reward, x, discount)
        values = self._values(x)
        if not self._learning:
            a = self._choose(values) if action is None else self._checked_action(action)
            self._x, self._a = x, a
            return a
        post = self.cut_on == "post_update" and self.cuts_traces
        if not post:
            a = self._choose(values) if action is None else self._checked_action(action)
        g = self.gamma if discount is None else discount
        qmax = max(values)
        delta = reward + g * qmax - self._q_last
        self.last_td_error = delta
        tr = self._traces
        tr.add_to(self._wf, self.alpha * delta)
        if post:  # S&B-1 Fig. 8.9: behave and cut on the updated values
            values = self._values(x)
            qmax = max(values)
            a = self._choose(values) if action is None else self._checked_action(action)
        if self.cuts_traces and values[a] != qmax:
            tr.clear()
        else:
            tr.decay(g * self.lam, self.zmin)
        q_new = self._mark(a, x)  # Q(s', a'), the executed action, from the updated weights
        self._q_last = values[a] if self.stale_q_last else q_new
        self.steps += 1
        self._x, self._a = x, a
        return a

    def _truncation_target(self, values: list[float]) -> float:
        return max(values)


class NaiveQLambda(WatkinsQLambda):
    """Naive Q(λ): Watkins's Q(λ) without the cut (S&B-1 §7.6); no convergence guarantee."""

    algorithm = "naive_q_lambda"
    cuts_traces = False


class PengQLambda(LinearAgent):
    """Peng's Q(λ) (Peng & Williams 1996), lifted to features; experimental (spec §2.7).

    Two TD errors per step, with V(s) = max_b Q(s, b) and values recomputed with current weights::

        e  = r + γ·V(s') − V(s);   e' = r + γ·V(s') − Q(s, a)
        y *= γλ;  w += α·e·y       (y holds the pairs visited before (s, a))
        w[F(s, a)] += α·e';  mark F(s, a) in y

    Traces are never cut. At λ = 0 this is one-step Q-learning.
    """

    algorithm = "peng_q_lambda"
    allowed_traces = ("accumulating", "replacing", "none")

    def start(self, observation: Any, *, action: int | None = None) -> int:
        self._traces.clear()
        x = self._checked_features(observation)
        values = self._values(x)
        a = self._choose(values) if action is None else self._checked_action(action)
        self._x, self._a = x, a
        self._in_episode = True
        return a

    def _peng_update(self, reward: float, v_next: float, g: float) -> None:
        x, a = self._x, self._a
        values = self._values(x)  # weights changed since s was seen
        e = reward + g * v_next - max(values)
        e_action = reward + g * v_next - values[a]
        self.last_td_error = e_action
        tr = self._traces
        tr.decay(g * self.lam, self.zmin)
        tr.add_to(self._wf, self.alpha * e)
        np.add.at(self._wf, x * self.n_actions + a, self.alpha * e_action)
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
            self._peng_update(reward, max(values), g)
            self._mark(self._a, self._x)
        self._x, self._a = x_next, a_next
        return a_next

    def end(self, reward: float, observation: Any = None, *, discount: float | None = None) -> None:
        if not self._in_episode:
            self._require_episode("end")
        if self._learning:
            g = self.gamma if discount is None else discount
            v_next = 0.0
            if observation is not None and self.bootstrap_on_truncation:
                v_next = max(self._values(self._features(observation)))
            self._peng_update(reward, v_next, g)
        self._traces.clear()
        self._in_episode = False
        self._x = None
        self.episodes += 1
