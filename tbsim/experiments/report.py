"""``REPORT.md`` of ``tbsim experiment paper``: our Table 1 beside the paper's, the figures, and a
verdict with its statistic for each of the paper's qualitative claims."""

from __future__ import annotations

from typing import Any

from tbsim.experiments.analysis import SeriesSummary
from tbsim.experiments.claims import Claim
from tbsim.experiments.paper import GEOMETRIES, PAPER_CHOICES, TABLE1_ALPHAS, Choices, \
    Profile

__all__ = ["write_report", "write_timing", "sensitivity_rows"]

#: the paper's Table 1 spans -20.53 to -39.5; a setting "is in the paper's range" when the mean
#: of its cells lies in this interval
PAPER_RANGE = (-40.0, -20.0)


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


def _claims_markdown(claims: list[Claim]) -> list[str]:
    out = ["| experiment | claim | statistic | verdict | detail |", "|---|---|---|---|---|"]
    for cl in claims:
        out.append(f"| {cl.experiment} | {cl.claim} | {cl.statistic} | **{cl.verdict}** | "
                   f"{cl.detail} |")
    return out


def sensitivity_rows(grids: dict[str, Any]) -> list[dict[str, Any]]:
    """One row per interception setting of the sensitivity study: where its optimum lies, how
    its returns compare with the paper's range, and whether both match the paper."""
    out = []
    for name, g in grids.items():
        if g["meta"].get("study") != "interception":
            continue
        rows = g["rows"]
        means = [r["mean_return"] for r in rows if r["mean_return"] == r["mean_return"]]
        if not means:
            continue
        best = g["info"]["best"]
        mean = sum(means) / len(means)
        at_paper = best["gamma"] == 0.93 and best["alpha"] == 0.007
        in_range = PAPER_RANGE[0] <= mean <= PAPER_RANGE[1]
        out.append({
            "setting": name, "geometry": g["meta"]["geometry"],
            "alpha_mode": g["meta"]["alpha_mode"], "runs": g["runs"],
            "episodes": g["episodes"], "best_gamma": best["gamma"], "best_alpha": best["alpha"],
            "best_mean": best["mean_return"], "best_ci95_low": best["ci95_low"],
            "best_ci95_high": best["ci95_high"], "mean_over_cells": mean,
            "min_cell": min(means), "max_cell": max(means),
            "mean_steps": sum(r["mean_steps"] for r in rows) / len(rows),
            "spearman_with_paper": g["info"]["spearman"],
            "optimum_at_paper": at_paper, "returns_in_paper_range": in_range,
            "matches_paper": at_paper and in_range,
        })
    return out


def _sensitivity_markdown(grids: dict[str, Any], curves: dict[str, Any],
                          choices: Choices) -> list[str]:
    rows = sensitivity_rows(grids)
    shoot = {n: c for n, c in curves.items() if c["meta"].get("study") == "shooting"}
    if not rows and not shoot:
        return []
    L = ["## Sensitivity study: the choices the paper leaves open", ""]
    if rows:
        r0 = rows[0]
        L += [f"Interception, Sarsa(λ) replacing, λ 0.9, ε 0.1, on a reduced Table 1 grid "
              f"(γ × α, the paper's best cell γ 0.93, α 0.007 and the corners), {r0['runs']} "
              f"run(s) × {r0['episodes']} episodes per cell; every interception geometry under "
              "both readings of α (*total*: the step summed over the 8 tilings; *per_weight*: "
              "8× larger). \"optimum at paper\": the best of these cells is γ 0.93, α 0.007; "
              f"\"in range\": the mean over the cells lies in [{PAPER_RANGE[0]:g}, "
              f"{PAPER_RANGE[1]:g}] (the paper's Table 1 spans −20.5 to −39.5). Data: "
              "`sensitivity.csv`, `sens_*.csv`.", "",
              "Geometries: " + "; ".join(f"*{k}*: {v[0]}" for k, v in GEOMETRIES.items()) + ".",
              "",
              "| geometry | α | best cell (γ, α) | best mean [95% CI] | mean over cells | "
              "cells min to max | steps/episode | Spearman ρ with paper | optimum at paper | "
              "in range |", "|---|---|---|---|---|---|---|---|---|---|"]
        for r in rows:
            L.append(f"| {r['geometry']} | {r['alpha_mode']} | {r['best_gamma']}, "
                     f"{r['best_alpha']} | {_f(r['best_mean'])} [{_f(r['best_ci95_low'])}, "
                     f"{_f(r['best_ci95_high'])}] | {_f(r['mean_over_cells'])} | "
                     f"{_f(r['min_cell'])} to {_f(r['max_cell'])} | {_f(r['mean_steps'], 1)} | "
                     f"{_f(r['spearman_with_paper'])} | {'yes' if r['optimum_at_paper'] else 'no'} "
                     f"| {'yes' if r['returns_in_paper_range'] else 'no'} |")
        match = [r for r in rows if r["matches_paper"]]
        L += [""]
        if match:
            L += ["**Verdict:** the settings that put the optimum where the paper does *and* give "
                  "returns in its range: " + ", ".join(f"{r['geometry']} / α {r['alpha_mode']}"
                                                       for r in match) + ".", ""]
        else:
            opt = [r for r in rows if r["optimum_at_paper"]]
            rng = [r for r in rows if r["returns_in_paper_range"]]
            L += ["**Verdict:** no setting reproduces both the paper's optimum and its range of "
                  "returns. Optimum at γ 0.93, α 0.007: "
                  + (", ".join(f"{r['geometry']} / {r['alpha_mode']}" for r in opt) or "none")
                  + "; mean return in the paper's range: "
                  + (", ".join(f"{r['geometry']} / {r['alpha_mode']}" for r in rng) or "none")
                  + ".", ""]
    if shoot:
        L += ["Shooting (Fig. 6's extreme α, 0.05 and 0.15) under both goalies and both readings "
              "of α, with Fig. 6's two claims:", "",
              "| goalie | α | series | mean return (all) | goals (last episodes) | roughness | "
              "larger α faster | smaller α smoother |", "|---|---|---|---|---|---|---|---|"]
        for c in shoot.values():
            verdicts = [cl.verdict for cl in c["claims"]]
            for s in c["summaries"]:
                rough = float(s.rough.mean()) if s.rough.size else float("nan")
                L.append(f"| {c['meta']['goalie']} | {c['meta']['alpha_mode']} | {s.label} | "
                         f"{_f(s.mean_all[0])} | {_f(100 * s.success_tail, 1)}% | {_f(rough)} | "
                         + " | ".join(verdicts[:2]) + " |")
        L += [""]
    if choices == PAPER_CHOICES:
        L += ["Why these defaults (chosen on a 3 runs × 600 episodes run of this study): they "
              "are the readings under which the paper's qualitative results appear at all. With "
              "α per weight, interception learns at the paper's α 0.005–0.007; with α total its "
              "cells stay near the random policy's return unless α ≥ 0.02. The *near* geometry "
              "shows that learning most clearly; no geometry gives the paper's range of returns. "
              "Against the tracking goalie the shooter hardly ever scores; against the patrolling "
              "one it learns, and only with α total does the larger α converge faster, as Fig. 6 "
              "says. Check these statements against the tables above, which this run produced.",
              ""]
    L += ["**Defaults of this report** (`--set` to change; e.g. `--set alpha_mode=total "
          "--set geometry=far --set goalie=tracking`, or a raw option `--set "
          "interception.launch_speed=0.7`): " + ", ".join(
              f"{k} = {v}" for k, v in choices.describe().items() if v not in ({}, ())) + ".", ""]
    return L


def _curve_markdown(name: str, curve: dict[str, Any], plots: bool, heading: str) -> list[str]:
    """A figure's section: heading, where its data and plot are, and its series table."""
    L = [f"{heading} {curve['title']}", "",
         f"Data: `{name}.csv`" + (f", plot `{name}.png`." if plots else "."), ""]
    if plots:
        L += [f"![{name}]({name}.png)", ""]
    return L + _series_markdown(curve["summaries"], curve["tail"]) + [""]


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


def write_report(path: str, *, profile: Profile, command: str, n_runs: int, n_episodes: int,
                 grids: dict[str, Any], curves: dict[str, Any], claims: list[Claim],
                 plots: bool, version: str, math: str, choices: Choices) -> None:
    """REPORT.md: a function of the runs only (no timings, no paths), so reruns reproduce it."""
    L: list[str] = []
    geo = GEOMETRIES[choices.geometry][0]
    L += ["# Leng & Lim (2011) reproduced with tbsim", "",
          f"Profile **{profile.name}**: {profile.episodes_interception} episodes per interception run, "
          f"{profile.episodes_shooting} per shooting run; {profile.runs_table} runs per Table 1 cell, "
          f"{profile.runs_figures} per figure series; learning curves are {profile.window}-episode "
          f"moving averages (mean ± 1 s.e. over runs); \"last\" means the final {profile.tail} "
          "episodes.", "",
          f"Command: `{command}` — tbsim {version}, {math} math; {n_runs} runs, {n_episodes} "
          "episodes. Timings and the machine's throughput are in `TIMING.md` (the only file a "
          "rerun changes).", ""]
    L += ["## Set-up", "",
          "Scenarios `descriptions/shooting.dsc` and `descriptions/interception.dsc` (their comments "
          "list every default taken from the spec where the paper is silent). Learner: the paper's "
          "8×8×10×10 grid, 8 tilings with random offsets, ε-greedy ε 0.1, one decision per 50 ms "
          f"step. Open choices (see the sensitivity study below): interception geometry "
          f"*{choices.geometry}* ({geo}); the paper's α read as *{choices.alpha_mode}* for "
          f"interception and *{choices.shooting_alpha_mode}* for shooting (*total*: the step "
          "summed over the 8 tilings, per weight α/8; *per_weight*: α per weight); shooting "
          f"goalie *{choices.goalie}*. Run r of every configuration uses the same seed (common "
          "random numbers). Statistics: Welch's two-sample t-test on per-run values, two-sided, "
          "α = 0.05; confidence intervals are Student-t 95%.", ""]
    main = {n: g for n, g in grids.items() if not n.startswith("sens_")}
    for name, g in main.items():
        rows = g["rows"]
        L += [f"## {g['title']}", "",
              f"Mean return per episode over all episodes of a run, averaged over runs (± s.e.); "
              f"bold: best cell. Data: `{name}.csv`" + (f", plot `{name}.png`." if plots else "."), ""]
        if plots:
            L += [f"![{name}]({name}.png)", ""]
        L += ["**tbsim:**", ""] + _grid_markdown(rows, "mean_return") + [""]
        L += [f"**tbsim, last {profile.tail} episodes:**", ""] + _grid_markdown(rows, "mean_return_last") + [""]
        L += ["**Leng & Lim (2011), Table 1:**", ""] + _grid_markdown(rows, "paper") + [""]
        lengths = [r["mean_steps"] for r in rows if r["mean_steps"] == r["mean_steps"]]
        if lengths:
            L += [f"Mean episode length over the cells: {min(lengths):.1f} to {max(lengths):.1f} "
                  "steps.", ""]
    paper_curves = {n: c for n, c in curves.items() if not n.startswith(("sens_", "ext_"))}
    ext_curves = {n: c for n, c in curves.items() if n.startswith("ext_")}
    for name, c in paper_curves.items():
        L += _curve_markdown(name, c, plots, "##")
    L += ["## The paper's claims against our numbers", ""]
    counts: dict[str, int] = {}
    for cl in claims:
        counts[cl.verdict] = counts.get(cl.verdict, 0) + 1
    if counts:
        L += ["Verdicts: " + ", ".join(f"{v} {n}" for v, n in sorted(counts.items())) + ".", ""]
    L += _claims_markdown(claims)
    L += ["", "Absolute values are not comparable with the paper's: its episode geometry, decision "
          "rate and averaging are not stated (spec §1.4). Compare trends and where optima lie.", ""]
    if ext_curves:
        L += ["## Extension: Peng's Q(λ) and true online Sarsa(λ) (not in the paper)", "",
              "The same interception task and settings as Figs 9 and 11, with two algorithms the "
              "paper does not test; their α is Sarsa(λ)'s best (0.007), not tuned for them. The "
              "verdicts below are our findings, not the paper's claims.", ""]
        for name, c in ext_curves.items():
            L += _curve_markdown(name, c, plots, "###") + _claims_markdown(c["claims"]) + [""]
    L += _sensitivity_markdown(grids, curves, choices)
    if not plots:
        L += ["*No PNG plots: matplotlib is not installed (`pip install \"tbsim[plot]\"`); the CSV "
              "files hold the same data.*", ""]
    with open(path, "w", encoding="utf-8") as f:
        f.write("\n".join(L))


def write_timing(path: str, *, command: str, elapsed_s: float, n_runs: int, n_new: int,
                 n_steps: int, jobs: int, full_estimate_s: float | None) -> None:
    """TIMING.md: what this invocation did and how long it took (differs between reruns)."""
    L = ["# Timing of the last invocation", "",
         f"Command: `{command}` with {jobs} worker(s).", "",
         f"{n_runs} runs; this invocation played {n_new} new episodes ({n_steps} simulation "
         f"steps) in {elapsed_s / 60:.1f} min of wall time"
         + (f" ({n_steps / elapsed_s:.0f} steps/s)" if elapsed_s > 0 and n_steps else "")
         + "; runs found complete were reused.", ""]
    if full_estimate_s:
        L += [f"Estimated wall time of `--profile full` with the same workers: "
              f"{full_estimate_s / 3600:.2f} h ({full_estimate_s / 60:.0f} min), from this run's "
              "steps per second and the episode lengths it saw per configuration (early episodes "
              "are long, so a short profile over-estimates).", ""]
    with open(path, "w", encoding="utf-8") as f:
        f.write("\n".join(L))
