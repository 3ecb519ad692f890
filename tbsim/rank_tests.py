"""Two-sample tests for comparing tbsim's distributions with Java's (no SciPy needed).

Used where TeamBots' own runs are irreproducible (unseeded ``Math.random()``): tbsim's seeds are
compared with many Java runs by rank (Mann-Whitney U) and by proportion (Fisher's exact test).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from math import erfc, exp, lgamma, sqrt

__all__ = ["TestResult", "mann_whitney", "fisher_exact"]


@dataclass(frozen=True)
class TestResult:
    """A test statistic and its two-sided p-value."""

    statistic: float
    p: float


def _ranks(values: Sequence[float]) -> tuple[list[float], list[int]]:
    """Mid-ranks (1-based) of ``values`` and the sizes of their tie groups."""
    order = sorted(range(len(values)), key=lambda i: values[i])
    ranks = [0.0] * len(values)
    ties = []
    i = 0
    while i < len(order):
        j = i
        while j + 1 < len(order) and values[order[j + 1]] == values[order[i]]:
            j += 1
        mid = (i + j) / 2 + 1
        for k in range(i, j + 1):
            ranks[order[k]] = mid
        ties.append(j - i + 1)
        i = j + 1
    return ranks, ties


def mann_whitney(a: Sequence[float], b: Sequence[float]) -> TestResult:
    """Mann-Whitney U of ``a`` against ``b``: U of ``a`` and the two-sided p-value from the normal
    approximation with tie correction and continuity correction (fine for samples of 10+)."""
    n1 = len(a)
    n2 = len(b)
    if n1 == 0 or n2 == 0:
        raise ValueError("both samples must be non-empty")
    ranks, ties = _ranks(list(a) + list(b))
    u = sum(ranks[:n1]) - n1 * (n1 + 1) / 2
    n = n1 + n2
    mean = n1 * n2 / 2
    tie_term = sum(t * t * t - t for t in ties) / (n * (n - 1))
    var = n1 * n2 / 12 * ((n + 1) - tie_term)
    if var <= 0:
        return TestResult(u, 1.0)  # every value equal
    z = (abs(u - mean) - 0.5) / sqrt(var)
    if z < 0:
        z = 0.0
    return TestResult(u, min(1.0, erfc(z / sqrt(2))))


def _log_hyper(k: int, n1: int, n2: int, m: int) -> float:
    """log P(X = k) for X hypergeometric: k successes among n1 of n1 + n2 draws, m successes."""

    def log_choose(n: int, r: int) -> float:
        return lgamma(n + 1) - lgamma(r + 1) - lgamma(n - r + 1)

    return log_choose(n1, k) + log_choose(n2, m - k) - log_choose(n1 + n2, m)


def fisher_exact(hits_a: int, n_a: int, hits_b: int, n_b: int) -> TestResult:
    """Fisher's exact test of ``hits_a / n_a`` against ``hits_b / n_b``: the odds ratio (∞ or
    NaN where a cell is 0) and the two-sided p-value (sum of tables no likelier than observed)."""
    m = hits_a + hits_b
    lo = max(0, m - n_b)
    hi = min(n_a, m)
    observed = _log_hyper(hits_a, n_a, n_b, m)
    p = 0.0
    for k in range(lo, hi + 1):
        lp = _log_hyper(k, n_a, n_b, m)
        if lp <= observed + 1e-7:
            p += exp(lp)
    miss_a = n_a - hits_a
    miss_b = n_b - hits_b
    num = hits_a * miss_b
    den = miss_a * hits_b
    ratio = num / den if den else (float("inf") if num else float("nan"))
    return TestResult(ratio, min(1.0, p))
