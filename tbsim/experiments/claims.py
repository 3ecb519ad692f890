"""The paper's qualitative claims, each tested on our runs with a stated statistic.

Verdicts: *supported* (Welch's t-test, p < 0.05, in the claimed direction), *contradicted*
(p < 0.05 the other way), *not resolved* (p >= 0.05); for a claim of *no* difference,
*consistent* (p >= 0.05) or *not supported* (p < 0.05). Returns are "higher is better";
roughness (mean absolute change between successive episode returns, second half of each run) is
"lower is smoother".
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from tbsim.experiments.analysis import SeriesSummary
from tbsim.experiments.stats import spearman, t_cdf, welch

__all__ = ["Claim", "curve_claims", "table_claims"]

ALPHA = 0.05


@dataclass(frozen=True)
class Claim:
    experiment: str
    claim: str
    statistic: str
    verdict: str
    detail: str

    def as_row(self) -> dict[str, Any]:
        return {"experiment": self.experiment, "claim": self.claim, "statistic": self.statistic,
                "verdict": self.verdict, "detail": self.detail}


def _directional(exp: str, claim: str, stat: str, a: np.ndarray, b: np.ndarray,
                 lower_is_better: bool = False) -> Claim:
    if a.size < 2 or b.size < 2:
        return Claim(exp, claim, stat, "not tested", "fewer than 2 runs")
    w = welch(a, b)
    better = w.diff < 0 if lower_is_better else w.diff > 0
    if w.p < ALPHA:
        verdict = "supported" if better else "contradicted"
    else:
        verdict = "not resolved"
    return Claim(exp, claim, stat, verdict, w.text())


def _same(exp: str, claim: str, stat: str, a: np.ndarray, b: np.ndarray) -> Claim:
    if a.size < 2 or b.size < 2:
        return Claim(exp, claim, stat, "not tested", "fewer than 2 runs")
    w = welch(a, b)
    return Claim(exp, claim, stat, "consistent" if w.p >= ALPHA else "not supported", w.text())


def _get(sums: list[SeriesSummary], prefix: str) -> SeriesSummary:
    for s in sums:
        if s.label.startswith(prefix):
            return s
    raise KeyError(prefix)


def curve_claims(name: str, sums: list[SeriesSummary], tail: int) -> list[Claim]:
    """The claims the paper makes about the figure ``name`` (fig6, fig7b, fig9, fig11, ...)."""
    base = "fig6" if name.startswith("sens_shoot") else \
        ("_".join(name.split("_")[:2]) if name.startswith("ext_") else name.split("_")[0])
    out: list[Claim] = []
    all_ = "mean return over all episodes per run"
    fin = f"mean return over the last {tail} episodes per run"
    rough = "roughness per run (lower = smoother)"
    if base == "fig6":
        lo, hi = _get(sums, "α = 0.05"), _get(sums, "α = 0.15")
        out.append(_directional(name, "a larger α converges faster (α 0.15 vs 0.05)", all_,
                                hi.per_run("all", tail), lo.per_run("all", tail)))
        out.append(_directional(name, "a smaller α gives a smoother curve (α 0.05 vs 0.15)", rough,
                                lo.per_run("rough", tail), hi.per_run("rough", tail),
                                lower_is_better=True))
    elif base == "fig7b":
        mid, lo, hi = _get(sums, "α = 0.007"), _get(sums, "α = 0.005"), _get(sums, "α = 0.01")
        out.append(_directional(name, "α 0.007 converges better than α 0.005", all_,
                                mid.per_run("all", tail), lo.per_run("all", tail)))
        out.append(_directional(name, "α 0.007 converges better than α 0.01", all_,
                                mid.per_run("all", tail), hi.per_run("all", tail)))
    elif base == "fig9":
        sarsa, wat, naive = _get(sums, "Sarsa"), _get(sums, "Watkins"), _get(sums, "naive")
        for s in (sarsa, wat, naive):
            out.append(_directional(name, f"{s.label} learns (final vs first {tail} episodes)",
                                    "per-run mean return, final vs first episodes",
                                    s.per_run("tail", tail), s.per_run("early", tail)))
        out.append(_same(name, "Sarsa(λ) and naive Q(λ) end up about the same", fin,
                         sarsa.per_run("tail", tail), naive.per_run("tail", tail)))
        out.append(_directional(name, "naive Q(λ) beats Watkins's Q(λ)", all_,
                                naive.per_run("all", tail), wat.per_run("all", tail)))
        out.append(_directional(name, "Sarsa(λ) is smoother than Watkins's Q(λ)", rough,
                                sarsa.per_run("rough", tail), wat.per_run("rough", tail), True))
        out.append(_directional(name, "Sarsa(λ) is smoother than naive Q(λ)", rough,
                                sarsa.per_run("rough", tail), naive.per_run("rough", tail), True))
    elif base == "ext_fig9":
        sarsa, wat = _get(sums, "Sarsa"), _get(sums, "Watkins")
        peng, tos = _get(sums, "Peng"), _get(sums, "true online")
        for s in (peng, tos):
            out.append(_directional(name, f"{s.label} learns (final vs first {tail} episodes)",
                                    "per-run mean return, final vs first episodes",
                                    s.per_run("tail", tail), s.per_run("early", tail)))
        out.append(_directional(name, "Peng's Q(λ) beats Watkins's Q(λ) (it never cuts traces)",
                                all_, peng.per_run("all", tail), wat.per_run("all", tail)))
        out.append(_directional(name, "Peng's Q(λ) beats Sarsa(λ)", all_,
                                peng.per_run("all", tail), sarsa.per_run("all", tail)))
        out.append(_directional(name, "true online Sarsa(λ) beats Sarsa(λ)", all_,
                                tos.per_run("all", tail), sarsa.per_run("all", tail)))
    elif base == "ext_fig11":
        none, rep = _get(sums, "Peng's Q(λ) no"), _get(sums, "Peng's Q(λ) rep")
        acc, tos = _get(sums, "Peng's Q(λ) acc"), _get(sums, "true online")
        out.append(_directional(name, "replacing traces speed up Peng's Q(λ) over no traces",
                                all_, rep.per_run("all", tail), none.per_run("all", tail)))
        out.append(_directional(name, "accumulating traces beat replacing traces (Peng's Q(λ))",
                                all_, acc.per_run("all", tail), rep.per_run("all", tail)))
        out.append(_directional(name, "true online Sarsa(λ) beats Peng's Q(λ) replacing", all_,
                                tos.per_run("all", tail), rep.per_run("all", tail)))
    elif base == "fig11":
        none, rep, acc = _get(sums, "no traces"), _get(sums, "replacing"), _get(sums, "accumulating")
        out.append(_directional(name, "replacing traces speed up convergence over no traces", all_,
                                rep.per_run("all", tail), none.per_run("all", tail)))
        out.append(_directional(name, "accumulating traces speed up convergence over no traces",
                                all_, acc.per_run("all", tail), none.per_run("all", tail)))
        out.append(_directional(name, "accumulating traces beat replacing traces", all_,
                                acc.per_run("all", tail), rep.per_run("all", tail)))
        out.append(_directional(name, "accumulating traces beat replacing traces (final)", fin,
                                acc.per_run("tail", tail), rep.per_run("tail", tail)))
    return out


def table_claims(name: str, rows: list[dict[str, Any]], cell_runs: dict[tuple[float, float],
                 np.ndarray]) -> tuple[list[Claim], dict[str, Any]]:
    """Where the optimum of our Table 1 lies against the paper's, and how the grids agree."""
    ours = [r["mean_return"] for r in rows]
    paper = [r["paper"] for r in rows]
    rho = spearman(ours, paper) if len(rows) > 2 else float("nan")
    best = max(rows, key=lambda r: r["mean_return"])
    info = {"best": best, "spearman": rho}
    claims: list[Claim] = []
    region = 0.005 <= best["alpha"] <= 0.007 and 0.92 <= best["gamma"] <= 0.94
    claims.append(Claim(
        name, "the best α, γ lie at α 0.005–0.007, γ 0.92–0.94", "cell with the highest mean",
        "supported" if region else "contradicted",
        f"our best cell: γ {best['gamma']}, α {best['alpha']} "
        f"(mean {best['mean_return']:.3f}, 95% CI {best['ci95_low']:.3f} to {best['ci95_high']:.3f})",
    ))
    key = (0.93, 0.007)
    if key in cell_runs and (best["gamma"], best["alpha"]) != key:
        w = welch(cell_runs[(best["gamma"], best["alpha"])], cell_runs[key])
        claims.append(Claim(
            name, "γ 0.93, α 0.007 is the best cell", "our best cell minus the paper's best cell",
            "contradicted" if w.p < ALPHA else "not resolved", w.text()))
    elif key in cell_runs:
        claims.append(Claim(name, "γ 0.93, α 0.007 is the best cell", "cell with the highest mean",
                            "supported", "it is our best cell too"))
    if len(rows) > 3 and rho == rho and abs(rho) < 1.0:
        n = len(rows)
        t = rho * ((n - 2) / (1.0 - rho * rho)) ** 0.5
        p = 2.0 * (1.0 - t_cdf(abs(t), n - 2))
        verdict = ("supported" if rho > 0 else "contradicted") if p < ALPHA else "not resolved"
        claims.append(Claim(
            name, "our grid ranks the cells as the paper's does",
            "Spearman rank correlation with the paper's Table 1 (t approximation)", verdict,
            f"ρ = {rho:.2f} over {n} cells, p = {p:.3g}"))
    return claims, info
