"""Reads of the weight rows on the agents' per-step path, as loops for the compiled build.

``rows.pxd`` types these loops; compiled, they replace numpy's calls on arrays of a few elements
(``take`` + ``add.reduce`` + ``tolist``), which cost more than the arithmetic. Each does the same
double operations in the same order as the numpy code in :mod:`tbsim.learning.agent_base`, so
both builds give the same bits. Interpreted, numpy is faster, and the agents use it
(:data:`COMPILED` says which build runs).
"""

from __future__ import annotations

import numpy as np

__all__ = ["COMPILED", "column_sums", "flat_indices", "sum_at"]

#: True when this module runs as its compiled extension.
COMPILED = not __file__.endswith(".py")


def column_sums(wf: np.ndarray, x: np.ndarray, n_actions: int) -> list[float]:
    """Q(s, ·) = ``np.add.reduce(wt.take(x, 0), 0).tolist()`` with ``wf`` the flat view of
    ``wt``: per action, 0.0 plus the rows in the order of ``x`` (numpy's order on axis 0)."""
    out = []
    n = x.shape[0]
    for a in range(n_actions):
        total = 0.0
        for t in range(n):
            total += wf[x[t] * n_actions + a]
        out.append(total)
    return out


def flat_indices(x: np.ndarray, n_actions: int, action: int) -> list[int]:
    """``(x * n_actions + action).tolist()``: the flat weight indices of F(s, a)."""
    return [x[t] * n_actions + action for t in range(x.shape[0])]


def sum_at(wf: np.ndarray, flats: list[int]) -> float:
    """``sum(wf.take(flats).tolist())``: Python's sum of floats, 0 then left to right."""
    total = 0.0
    for f in flats:
        total += wf[f]
    return total
