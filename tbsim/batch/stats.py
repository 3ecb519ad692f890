"""Summaries of finished games: means with Student-t 95% intervals, wins/draws/losses, standings."""

from __future__ import annotations

import math
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field

from tbsim.batch.specs import GameResult


def _norm_ppf(p: float) -> float:
    """The standard normal quantile (Acklam's rational approximation, |error| < 1.2e-9)."""
    a = (-3.969683028665376e01, 2.209460984245205e02, -2.759285104469687e02,
         1.383577518672690e02, -3.066479806614716e01, 2.506628277459239e00)
    b = (-5.447609879822406e01, 1.615858368580409e02, -1.556989798598866e02,
         6.680131188771972e01, -1.328068155288572e01)
    c = (-7.784894002430293e-03, -3.223964580411365e-01, -2.400758277161838e00,
         -2.549732539343734e00, 4.374664141464968e00, 2.938163982698783e00)
    d = (7.784695709041462e-03, 3.224671290700398e-01, 2.445134137142996e00, 3.754408661907416e00)
    lo = 0.02425
    if p < lo:
        q = math.sqrt(-2 * math.log(p))
        return (((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) / \
            ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1)
    if p > 1 - lo:
        return -_norm_ppf(1 - p)
    q = p - 0.5
    r = q * q
    return (((((a[0] * r + a[1]) * r + a[2]) * r + a[3]) * r + a[4]) * r + a[5]) * q / \
        (((((b[0] * r + b[1]) * r + b[2]) * r + b[3]) * r + b[4]) * r + 1)


def t_quantile(p: float, df: int) -> float:
    """Student's t quantile: exact for 1 and 2 degrees of freedom, else the Cornish–Fisher
    expansion (at p = 0.975: 3.179 for the true 3.182 at 3 degrees of freedom, within 0.001 from 4)."""
    if df < 1:
        raise ValueError("df must be at least 1")
    if df == 1:
        return math.tan(math.pi * (p - 0.5))
    if df == 2:
        return (2 * p - 1) * math.sqrt(2 / (4 * p * (1 - p)))
    z = _norm_ppf(p)
    n = float(df)
    g1 = (z**3 + z) / 4
    g2 = (5 * z**5 + 16 * z**3 + 3 * z) / 96
    g3 = (3 * z**7 + 19 * z**5 + 17 * z**3 - 15 * z) / 384
    g4 = (79 * z**9 + 776 * z**7 + 1482 * z**5 - 1920 * z**3 - 945 * z) / 92160
    return z + g1 / n + g2 / n**2 + g3 / n**3 + g4 / n**4


@dataclass(frozen=True)
class MeanCI:
    """A sample mean and the half-width of its 95% confidence interval (None below 2 values)."""

    n: int
    mean: float
    half_width: float | None

    def __str__(self) -> str:
        if self.n == 0:
            return "-"
        if self.half_width is None:
            return f"{self.mean:.2f}"
        return f"{self.mean:.2f} ± {self.half_width:.2f}"


def mean_ci(values: Sequence[float], level: float = 0.95) -> MeanCI:
    n = len(values)
    if n == 0:
        return MeanCI(0, math.nan, None)
    mean = sum(values) / n
    if n < 2:
        return MeanCI(n, mean, None)
    var = sum((v - mean) ** 2 for v in values) / (n - 1)
    return MeanCI(n, mean, t_quantile(0.5 + level / 2, n - 1) * math.sqrt(var / n))


@dataclass(frozen=True)
class BatchSummary:
    games: int
    ok: int
    failed: int
    timed_out: int
    west: MeanCI
    east: MeanCI
    difference: MeanCI  # West minus East
    west_wins: int
    draws: int
    east_wins: int


def summarise(results: Iterable[GameResult]) -> BatchSummary:
    rs = list(results)
    scored = [r for r in rs if r.ok and r.west_score is not None and r.east_score is not None]
    w = [float(r.west_score) for r in scored]  # type: ignore[arg-type]
    e = [float(r.east_score) for r in scored]  # type: ignore[arg-type]
    return BatchSummary(
        games=len(rs),
        ok=sum(r.ok for r in rs),
        failed=sum(r.status == "failed" for r in rs),
        timed_out=sum(r.status == "timeout" for r in rs),
        west=mean_ci(w), east=mean_ci(e), difference=mean_ci([a - b for a, b in zip(w, e)]),
        west_wins=sum(a > b for a, b in zip(w, e)),
        draws=sum(a == b for a, b in zip(w, e)),
        east_wins=sum(a < b for a, b in zip(w, e)),
    )


def format_summary(s: BatchSummary, west_team: str, east_team: str) -> str:
    lines = [
        f"{s.games} games: {s.ok} ok, {s.failed} failed, {s.timed_out} over the wall-time limit",
        f"West {west_team}: mean score {s.west}  (95% CI)",
        f"East {east_team}: mean score {s.east}  (95% CI)",
        f"goal difference West - East: {s.difference}",
        f"West wins {s.west_wins}, draws {s.draws}, East wins {s.east_wins}",
    ]
    return "\n".join(lines)


# -- tournaments -------------------------------------------------------------------------------

@dataclass
class Standing:
    team: str
    played: int = 0
    wins: int = 0
    draws: int = 0
    losses: int = 0
    goals_for: int = 0
    goals_against: int = 0
    failed: int = 0
    goal_diffs: list[float] = field(default_factory=list)

    @property
    def points(self) -> int:
        return 3 * self.wins + self.draws

    @property
    def goal_difference(self) -> int:
        return self.goals_for - self.goals_against


def standings(results: Iterable[GameResult], teams: Sequence[str]) -> list[Standing]:
    """One line per team over the games it played (either side), best first: points, then goal
    difference, then goals scored, then the order given."""
    table = {t: Standing(t) for t in teams}
    for r in results:
        for me, other, gf, ga in ((r.west_team, r.east_team, r.west_score, r.east_score),
                                  (r.east_team, r.west_team, r.east_score, r.west_score)):
            st = table.setdefault(me, Standing(me))
            if not r.ok or gf is None or ga is None:
                st.failed += 1
                continue
            st.played += 1
            st.goals_for += gf
            st.goals_against += ga
            st.goal_diffs.append(float(gf - ga))
            if gf > ga:
                st.wins += 1
            elif gf == ga:
                st.draws += 1
            else:
                st.losses += 1
    order = {t: i for i, t in enumerate(teams)}
    return sorted(table.values(),
                  key=lambda s: (-s.points, -s.goal_difference, -s.goals_for, order.get(s.team, 1 << 30)))


def pairing_matrix(results: Iterable[GameResult], teams: Sequence[str]) -> dict[tuple[str, str], tuple[int, int, int, int]]:
    """(West team, East team) → (games, West wins, draws, East wins) over the finished games."""
    out: dict[tuple[str, str], list[int]] = {}
    for r in results:
        if not r.ok or r.west_score is None or r.east_score is None:
            continue
        cell = out.setdefault((r.west_team, r.east_team), [0, 0, 0, 0])
        cell[0] += 1
        cell[1 if r.west_score > r.east_score else 2 if r.west_score == r.east_score else 3] += 1
    return {k: tuple(v) for k, v in out.items()}  # type: ignore[misc]
