"""``REPORT.md`` of ``tbsim experiment paper``: our Table 1 beside the paper's, the figures, and a
verdict with its statistic for each of the paper's qualitative claims."""

from __future__ import annotations

from typing import Any

from tbsim.experiments.analysis import SeriesSummary
from tbsim.experiments.claims import Claim
from tbsim.experiments.paper import TABLE1_ALPHAS, Profile

__all__ = ["write_report"]


def _f(x: float, nd: int = 2) -> str:
    return "–" if x != x else f"{x:.{nd}f}"


def _grid_markdown(rows: list[dict[str, Any]], key: str, nd: int = 2) -> list[str]:
    gammas = sorted({r["gamma"] for r in rows}, reverse=True)
    alphas = [a for a in TABLE1_ALPHAS if any(r["alpha"] == a for r in rows)]
    out = ["| γ \\ α | " + " | ".join(str(a) for a in alphas) + " |",
           "|---|" + "---|" * len(alphas)]
    best = max(rows, key=lambda r: r[key])
    for g in gammas:
        cells = []
        for a in alphas:
            r = next(r for r in rows if r["gamma"] == g and r["alpha"] == a)
            text = _f(r[key], nd)
            if key == "mean_return" and r["se"] == r["se"]:
                text += f" ± {r['se']:.2f}"
            cells.append(f"**{text}**" if r is best else text)
        out.append(f"| {g} | " + " | ".join(cells) + " |")
    return out


def _series_markdown(sums: list[SeriesSummary], tail: int) -> list[str]:
    out = [f"| series | runs | mean return (all episodes) | mean return (last {tail}) | "
           f"success (last {tail}) | steps/episode | roughness |",
           "|---|---|---|---|---|---|---|"]
    for s in sums:
        m, _, lo, hi = s.mean_all
        t, _, tlo, thi = s.mean_tail
        rough = float(s.rough.mean()) if s.rough.size else float("nan")
        out.append(f"| {s.label} | {s.data.n} | {_f(m)} [{_f(lo)}, {_f(hi)}] | "
                   f"{_f(t)} [{_f(tlo)}, {_f(thi)}] | {_f(100 * s.success_tail, 1)}% | "
                   f"{_f(s.mean_steps, 1)} | {_f(rough)} |")
    return out


def write_report(path: str, *, profile: Profile, command: str, elapsed_s: float,
                 n_runs: int, n_episodes: int, n_steps: int, grids: dict[str, Any],
                 curves: dict[str, Any], claims: list[Claim], plots: bool,
                 full_estimate_s: float | None, version: str, math: str, jobs: int) -> None:
    L: list[str] = []
    L += ["# Leng & Lim (2011) reproduced with tbsim", "",
          f"Profile **{profile.name}**: {profile.episodes_interception} episodes per interception run, "
          f"{profile.episodes_shooting} per shooting run; {profile.runs_table} runs per Table 1 cell, "
          f"{profile.runs_figures} per figure series; learning curves are {profile.window}-episode "
          f"moving averages (mean ± 1 s.e. over runs); \"last\" means the final {profile.tail} episodes.",
          "",
          f"Command: `{command}` — tbsim {version}, {math} math, {jobs} worker(s). "
          f"{n_runs} runs, {n_episodes} episodes; this invocation ran {n_steps} simulation steps "
          f"in {elapsed_s / 60:.1f} min of wall time (runs found complete are reused).", ""]
    if full_estimate_s:
        L += [f"The full profile (30 runs × 2000 episodes per configuration, ×8 check over the whole "
              f"grid) needs about {full_estimate_s / 3600:.1f} h on this machine with the same number "
              "of workers (estimated from this run's steps per second and the episode lengths seen here).", ""]
    L += ["## Set-up", "",
          "Scenarios `descriptions/shooting.dsc` and `descriptions/interception.dsc` (their comments list "
          "every default taken from the spec where the paper is silent). Learner: the paper's 8×8×10×10 "
          "grid, 8 tilings with random offsets, ε-greedy ε 0.1, one decision per 50 ms step; the paper's "
          "α is read as the step size summed over the 8 tilings (per weight α/8, spec §1.6). Because "
          "that reading is an inference, every interception experiment is repeated with α per weight "
          "(8× larger), marked *per weight*. Run r of every configuration uses the same seed (common "
          "random numbers). Statistics: Welch's two-sample t-test on per-run values, two-sided, "
          "α = 0.05; confidence intervals are Student-t 95%.", ""]
    for name, g in grids.items():
        rows = g["rows"]
        L += [f"## {g['title']}", "",
              f"Mean return per episode over all episodes of a run, averaged over runs (± s.e.); "
              f"bold: best cell. Data: `{name}.csv`" + (f", plot `{name}.png`." if plots else "."), ""]
        L += ["**tbsim:**", ""] + _grid_markdown(rows, "mean_return") + [""]
        L += [f"**tbsim, last {profile.tail} episodes:**", ""] + _grid_markdown(rows, "mean_return_last") + [""]
        if name == "table1":
            L += ["**Leng & Lim (2011), Table 1:**", ""] + _grid_markdown(rows, "paper") + [""]
        lengths = [r["mean_steps"] for r in rows if r["mean_steps"] == r["mean_steps"]]
        if lengths:
            L += [f"Mean episode length over the cells: {min(lengths):.1f} to {max(lengths):.1f} "
                  "steps (choosing the heading at random takes about 78; the best fixed heading "
                  "about 34).", ""]
    for name, c in curves.items():
        L += [f"## {c['title']}", "",
              f"Data: `{name}.csv`" + (f", plot `{name}.png`." if plots else "."), ""]
        L += _series_markdown(c["summaries"], profile.tail) + [""]
    L += ["## The paper's claims against our numbers", "",
          "| experiment | paper's claim | statistic | verdict | detail |", "|---|---|---|---|---|"]
    for cl in claims:
        L.append(f"| {cl.experiment} | {cl.claim} | {cl.statistic} | **{cl.verdict}** | {cl.detail} |")
    L += ["", "Absolute values are not comparable with the paper's: its episode geometry, decision "
          "rate and averaging are not stated (spec §1.4). Compare trends and where optima lie.", ""]
    if not plots:
        L += ["*No PNG plots: matplotlib is not installed (`pip install \"tbsim[plot]\"`); the CSV "
              "files hold the same data.*", ""]
    with open(path, "w", encoding="utf-8") as f:
        f.write("\n".join(L))
