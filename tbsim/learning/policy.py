"""ε-greedy action choice and step-size conventions shared by every agent.

Random draws (all from the agent's own seeded ``numpy.random.Generator``, in this order):

1. if ε > 0: one uniform ``u``; the action is exploratory when ``u < ε``;
2. exploratory: one uniform ``v``, action ``floor(v * n_actions)`` — uniform over *all* actions, so
   it may be the greedy one (spec §1.6);
3. greedy: ties among the maximising actions are broken uniformly at random with one uniform ``v``,
   ``best[floor(v * len(best))]``; no draw is made when the maximiser is unique. Actions tie when
   their values are exactly equal (never ``np.argmax``, which always picks the first).

``floor(v * k)`` with a 53-bit uniform ``v`` is uniform over ``k`` values up to a bias below 1e-15
for any practical ``k``, and is several times cheaper than ``Generator.integers`` per call.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence

import numpy as np

__all__ = ["epsilon_greedy", "greedy_actions", "alpha_per_weight", "alpha_total", "uniform_of"]

_TWO_M53 = 1.0 / 9007199254740992.0


def uniform_of(rng: np.random.Generator) -> Callable[[], float]:
    """``rng.random`` as a cheaper callable giving the same doubles and leaving the same state.

    ``Generator.random()`` costs about 1 µs a call, the agents' largest per-step cost; for PCG64
    (``default_rng``) it is ``(next64 >> 11) * 2**-53``, which ``bit_generator.random_raw()``
    (one ``next64``) gives for a third of that. Other bit generators keep ``rng.random``.
    """
    bitgen = rng.bit_generator
    if type(bitgen) is not np.random.PCG64:
        return rng.random
    raw = bitgen.random_raw

    def uniform() -> float:
        return (raw() >> 11) * _TWO_M53

    uniform.raw = raw  # type: ignore[attr-defined]  # compiled callers draw with it directly
    return uniform


def greedy_actions(values: Sequence[float]) -> list[int]:
    """Indices of every action whose value equals the maximum (compare values, not indices)."""
    qmax = max(values)
    return [i for i, v in enumerate(values) if v == qmax]


def epsilon_greedy(values: list[float], epsilon: float, uniform: Callable[[], float]) -> int:
    """Choose an action from ``values`` ε-greedily; ``uniform`` is e.g. ``generator.random``.

    Raises FloatingPointError if the values hold NaN, which only happens when learning diverged.
    """
    if epsilon > 0.0 and uniform() < epsilon:
        return int(uniform() * len(values))
    qmax = max(values)
    if values.count(qmax) == 1:
        return values.index(qmax)
    best = [i for i, v in enumerate(values) if v == qmax]
    if not best:
        raise FloatingPointError(f"action values are not comparable (NaN?): {values}")
    return best[int(uniform() * len(best))]


def alpha_per_weight(alpha_total: float, num_active: int) -> float:
    """Per-weight step size from a total one (the Keepaway/HFO convention, spec §1.6).

    With ``num_active`` binary features active per state (the number of tilings), one update moves
    Q(s, a) by about ``alpha_per_weight * num_active * δ``; so the book's "α = 0.5/8" for 8 tilings is
    ``alpha_total = 0.5``. Agents take the per-weight value as ``alpha``.
    """
    if num_active < 1:
        raise ValueError("num_active must be at least 1")
    return float(alpha_total) / int(num_active)


def alpha_total(alpha: float, num_active: int) -> float:
    """Inverse of :func:`alpha_per_weight`."""
    return float(alpha) * int(num_active)
