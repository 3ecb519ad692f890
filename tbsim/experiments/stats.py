"""Statistics for learning curves and comparisons, in numpy only (no scipy).

* learning curves: trailing moving average per run, then mean and standard error across runs;
* :func:`welch` — Welch's two-sample t-test (two-sided p-value from Student's t distribution,
  computed through the regularised incomplete beta function by its continued fraction);
* :func:`mean_ci` — mean and 95% confidence interval (Student's t);
* :func:`spearman` — Spearman's rank correlation (average ranks for ties).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from collections.abc import Sequence

import numpy as np

__all__ = [
    "moving_average",
    "curve_stats",
    "roughness",
    "welch",
    "WelchResult",
    "mean_ci",
    "t_cdf",
    "t_quantile",
    "spearman",
]


def moving_average(x: Sequence[float], window: int) -> np.ndarray:
    """Trailing mean over the last ``window`` values (fewer at the start)."""
    a = np.asarray(x, dtype=np.float64)
    if a.size == 0:
        return a
    c = np.cumsum(np.insert(a, 0, 0.0))
    idx = np.arange(1, a.size + 1)
    lo = np.maximum(idx - window, 0)
    return (c[idx] - c[lo]) / (idx - lo)


def curve_stats(runs: Sequence[Sequence[float]], window: int) -> tuple[np.ndarray, np.ndarray, int]:
    """Across-run mean and standard error of the per-run moving averages (runs truncated to the
    shortest); returns (mean, se, number of runs)."""
    n = min(len(r) for r in runs)
    m = np.stack([moving_average(r[:n], window) for r in runs])
    mean = m.mean(axis=0)
    se = m.std(axis=0, ddof=1) / math.sqrt(len(runs)) if len(runs) > 1 else np.zeros(n)
    return mean, se, len(runs)


def roughness(x: Sequence[float]) -> float:
    """Mean absolute difference between successive episode returns (how jumpy a run is)."""
    a = np.asarray(x, dtype=np.float64)
    return float(np.mean(np.abs(np.diff(a)))) if a.size > 1 else 0.0


# -- Student's t ---------------------------------------------------------------------------------
def _betacf(a: float, b: float, x: float) -> float:
    """Continued fraction of the incomplete beta function (modified Lentz's method)."""
    tiny = 1e-300
    qab, qap, qam = a + b, a + 1.0, a - 1.0
    c = 1.0
    d = 1.0 - qab * x / qap
    d = tiny if abs(d) < tiny else d
    d = 1.0 / d
    h = d
    for m in range(1, 300):
        m2 = 2 * m
        aa = m * (b - m) * x / ((qam + m2) * (a + m2))
        d = 1.0 + aa * d
        d = tiny if abs(d) < tiny else d
        c = 1.0 + aa / c
        c = tiny if abs(c) < tiny else c
        d = 1.0 / d
        h *= d * c
        aa = -(a + m) * (qab + m) * x / ((a + m2) * (qap + m2))
        d = 1.0 + aa * d
        d = tiny if abs(d) < tiny else d
        c = 1.0 + aa / c
        c = tiny if abs(c) < tiny else c
        d = 1.0 / d
        delta = d * c
        h *= delta
        if abs(delta - 1.0) < 1e-15:
            break
    return h


def _betainc(a: float, b: float, x: float) -> float:
    """Regularised incomplete beta I_x(a, b)."""
    if x <= 0.0:
        return 0.0
    if x >= 1.0:
        return 1.0
    ln = math.lgamma(a + b) - math.lgamma(a) - math.lgamma(b) + a * math.log(x) + b * math.log1p(-x)
    front = math.exp(ln)
    if x < (a + 1.0) / (a + b + 2.0):
        return front * _betacf(a, b, x) / a
    return 1.0 - front * _betacf(b, a, 1.0 - x) / b


def t_cdf(t: float, df: float) -> float:
    """P(T <= t) for Student's t with ``df`` degrees of freedom."""
    if math.isnan(t):
        return float("nan")
    if math.isinf(t):
        return 1.0 if t > 0 else 0.0
    x = df / (df + t * t)
    tail = 0.5 * _betainc(df / 2.0, 0.5, x)
    return 1.0 - tail if t > 0 else tail


def t_quantile(p: float, df: float) -> float:
    """The t with P(T <= t) = p (bisection; p in (0, 1))."""
    lo, hi = -1e3, 1e3
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if t_cdf(mid, df) < p:
            lo = mid
        else:
            hi = mid
    return 0.5 * (lo + hi)


def mean_ci(x: Sequence[float], level: float = 0.95) -> tuple[float, float, float, float]:
    """(mean, standard error, CI low, CI high) of a sample."""
    a = np.asarray(x, dtype=np.float64)
    n = a.size
    m = float(a.mean()) if n else float("nan")
    if n < 2:
        return m, float("nan"), float("nan"), float("nan")
    se = float(a.std(ddof=1) / math.sqrt(n))
    h = t_quantile(0.5 + level / 2.0, n - 1) * se
    return m, se, m - h, m + h


@dataclass(frozen=True)
class WelchResult:
    mean_a: float
    mean_b: float
    diff: float  # mean_a - mean_b
    ci_low: float
    ci_high: float
    t: float
    df: float
    p: float  # two-sided
    n_a: int
    n_b: int

    def text(self) -> str:
        return (f"diff {self.diff:+.3g} (95% CI {self.ci_low:+.3g} to {self.ci_high:+.3g}), "
                f"Welch t = {self.t:.2f}, df = {self.df:.1f}, p = {self.p:.3g}, "
                f"n = {self.n_a}/{self.n_b}")


def welch(a: Sequence[float], b: Sequence[float]) -> WelchResult:
    """Welch's t-test of mean(a) − mean(b) (two-sided), with the difference's 95% CI."""
    x = np.asarray(a, dtype=np.float64)
    y = np.asarray(b, dtype=np.float64)
    na, nb = x.size, y.size
    ma, mb = float(x.mean()), float(y.mean())
    if na < 2 or nb < 2:
        nan = float("nan")
        return WelchResult(ma, mb, ma - mb, nan, nan, nan, nan, nan, na, nb)
    va = float(x.var(ddof=1)) / na
    vb = float(y.var(ddof=1)) / nb
    se = math.sqrt(va + vb)
    diff = ma - mb
    if se == 0.0:
        p = 1.0 if diff == 0.0 else 0.0
        return WelchResult(ma, mb, diff, diff, diff, math.copysign(math.inf, diff) if diff else 0.0,
                           float(na + nb - 2), p, na, nb)
    t = diff / se
    df = (va + vb) ** 2 / (va * va / (na - 1) + vb * vb / (nb - 1))
    p = 2.0 * (1.0 - t_cdf(abs(t), df))
    h = t_quantile(0.975, df) * se
    return WelchResult(ma, mb, diff, diff - h, diff + h, t, df, max(0.0, min(1.0, p)), na, nb)


def _ranks(x: np.ndarray) -> np.ndarray:
    order = np.argsort(x, kind="mergesort")
    ranks = np.empty(x.size)
    ranks[order] = np.arange(1, x.size + 1)
    for v in np.unique(x):  # average ranks of ties
        m = x == v
        if m.sum() > 1:
            ranks[m] = ranks[m].mean()
    return ranks


def spearman(a: Sequence[float], b: Sequence[float]) -> float:
    """Spearman's rank correlation coefficient."""
    ra = _ranks(np.asarray(a, dtype=np.float64))
    rb = _ranks(np.asarray(b, dtype=np.float64))
    if ra.std() == 0 or rb.std() == 0:
        return float("nan")
    return float(np.corrcoef(ra, rb)[0, 1])
