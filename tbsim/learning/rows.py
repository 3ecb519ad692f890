"""Reads of an agent's weight rows on the per-step path, as loops for the compiled build.

``rows.pxd`` makes :class:`WeightRows` an extension type holding a typed view of the flat weights,
taken once; compiled, its loops replace numpy's calls on arrays of a few elements (``take`` +
``add.reduce`` + ``tolist``), which cost more than the arithmetic. Each does the same double
operations in the same order as the numpy code in :mod:`tbsim.learning.agent_base`, so both
builds give the same bits. Interpreted, numpy is faster and the agents use it (:data:`COMPILED`
says which build runs).
"""

from __future__ import annotations

from collections.abc import Callable
from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:
    from tbsim.learning.traces import SparseTraces

__all__ = ["COMPILED", "WeightRows", "SARSA", "WATKINS", "NAIVE"]

#: True when this module runs as its compiled extension.
COMPILED = not __file__.endswith(".py")

#: :meth:`WeightRows.td_step`'s bootstrap and cut rules
SARSA, WATKINS, NAIVE = 0, 1, 2


class WeightRows:
    """Q-value reads of one agent's flat weights ``wf`` (index = feature * n_actions + action)."""

    def __init__(self, wf: np.ndarray, n_actions: int) -> None:
        self.wf = wf
        self.array = wf
        self.n_actions = n_actions
        self.q = np.zeros(n_actions)  # Q(s, ·) of td_step's state
        self.feat = np.zeros(16, dtype=np.intp)  # td_step's feature indices
        self.delta = 0.0
        self.value_a = 0.0
        self.q_new = 0.0
        self.uniform = None  # td_step's generator, and its raw 64-bit draws if it has them
        self.raw = None

    def column_sums(self, x: list[int]) -> list[float]:
        """Q(s, ·) = ``np.add.reduce(wt.take(x, 0), 0).tolist()``: per action, 0.0 plus the
        rows in the order of ``x`` (numpy's order on axis 0)."""
        wf = self.wf
        A = self.n_actions
        out = []
        for a in range(A):
            total = 0.0
            for f in x:
                total += wf[f * A + a]
            out.append(total)
        return out

    def flat_indices(self, x: list[int], action: int) -> list[int]:
        """``(x * n_actions + action).tolist()``: the flat weight indices of F(s, a)."""
        A = self.n_actions
        return [f * A + action for f in x]

    def sum_at(self, flats: list[int]) -> float:
        """``sum(wf.take(flats).tolist())``: Python's sum of floats, 0 then left to right."""
        wf = self.wf
        total = 0.0
        for f in flats:
            total += wf[f]
        return total

    def td_step(self, tr: SparseTraces, xs: list[int], reward: float, g: float, gl: float,
                zmin: float, alpha: float, eps: float, uniform: Callable[[], float],
                q_last: float, mode: int, accumulate: bool) -> int:
        """One learning step of Sarsa(λ) (``mode`` SARSA) or Q(λ) (WATKINS, NAIVE) in the
        paper's ordering, as one call: what ``SarsaLambda.step`` / ``WatkinsQLambda.step`` do
        through ``_values``, ``_choose``, the store and ``_mark``, in the same order with the
        same doubles and the same draws. Returns a'; leaves δ, Q(s', a') before the update and
        Q(s', a') recomputed in :attr:`delta`, :attr:`value_a`, :attr:`q_new`."""
        if uniform is not self.uniform:
            self.uniform = uniform
            self.raw = getattr(uniform, "raw", None)
        A = self.n_actions
        m = len(xs)
        if m > self.feat.shape[0]:
            self.feat = np.zeros(m, dtype=np.intp)
        feat = self.feat
        for i in range(m):
            feat[i] = xs[i]
        wf = self.wf
        q = self.q
        qmax = 0.0
        imax = 0
        for a in range(A):  # Q(s', ·): 0.0 plus the rows in feature order (column_sums)
            total = 0.0
            for i in range(m):
                total += wf[feat[i] * A + a]
            q[a] = total
            if a == 0 or total > qmax:  # max(): the first of the largest, NaN only first
                qmax = total
                imax = a
        # ε-greedy with random tie-breaking: LinearAgent._choose's draws
        if eps > 0.0 and self._draw() < eps:
            a = int(self._draw() * A)
        elif qmax != qmax:  # values[0] is NaN: max() and count() find it (by identity)
            a = 0
        else:
            count = 0
            for i in range(A):
                if q[i] == qmax:
                    count += 1
            if count == 1:
                a = imax
            else:
                k = int(self._draw() * count)
                a = 0
                for i in range(A):
                    if q[i] == qmax:
                        if k == 0:
                            a = i
                            break
                        k -= 1
        value_a = q[a]
        if mode == SARSA:
            delta = reward + g * value_a - q_last
        else:
            delta = reward + g * qmax - q_last
        self.delta = delta
        self.value_a = value_a
        tr.add_to(self.array, alpha * delta)
        if mode == WATKINS and value_a != qmax:
            tr.clear()
        else:
            tr.decay(gl, zmin)
        flats = [f * A + a for f in xs]
        if accumulate:
            tr.add_many(flats, 1.0)
        else:
            tr.set_many(flats, 1.0)
        self.q_new = self.sum_at(flats)
        return a

    def _draw(self) -> float:
        """One uniform of ``self.uniform``: policy.uniform_of's ``(raw() >> 11) * 2**-53``
        without its Python frame when the generator is a PCG64."""
        if self.raw is None:
            return self.uniform()
        r = self.raw()
        return (r >> 11) * (1.0 / 9007199254740992.0)
