"""Reads of an agent's weight rows on the per-step path, as loops for the compiled build.

``rows.pxd`` makes :class:`WeightRows` an extension type holding a typed view of the flat weights,
taken once; compiled, its loops replace numpy's calls on arrays of a few elements (``take`` +
``add.reduce`` + ``tolist``), which cost more than the arithmetic. Each does the same double
operations in the same order as the numpy code in :mod:`tbsim.learning.agent_base`, so both
builds give the same bits. Interpreted, numpy is faster and the agents use it (:data:`COMPILED`
says which build runs).
"""

from __future__ import annotations

import numpy as np

__all__ = ["COMPILED", "WeightRows"]

#: True when this module runs as its compiled extension.
COMPILED = not __file__.endswith(".py")


class WeightRows:
    """Q-value reads of one agent's flat weights ``wf`` (index = feature * n_actions + action)."""

    def __init__(self, wf: np.ndarray, n_actions: int) -> None:
        self.wf = wf
        self.n_actions = n_actions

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
