"""``tbsim experiment paper``: run every configuration the paper's experiments need, then write
the tables, curves, plots and ``REPORT.md``.

Output directory::

    manifest.json                      profile, seeds, tbsim version
    configs/<key>/config.json          one learner configuration
    configs/<key>/runs/runNNN.csv      its runs (one row per episode)
    table1.csv, table1_per_weight.csv  α × γ grids (ours, with the paper's values)
    fig6.csv, fig7b.csv, fig9.csv, fig11.csv (+ _per_weight, fig6_patrol)   learning curves
    *.png                              plots (with matplotlib)
    claims.csv, REPORT.md              the paper's claims, tested

Runs already complete in the directory are not run again, so an interrupted command can simply be
started again (runs are resumed whole).
"""

from __future__ import annotations

import os
import time
from typing import Any

import numpy as np

from tbsim.errors import TbsimError
from tbsim.experiments.analysis import config_dir, curves_table, grid_table, load_config, write_csv
from tbsim.experiments.claims import curve_claims, table_claims
from tbsim.experiments.paper import PROFILES, SCENARIO_FILES, experiments, required_runs
from tbsim.experiments.parallel import run_specs
from tbsim.experiments.results import write_json
from tbsim.experiments.runner import LearningRunSpec

__all__ = ["run_paper", "scenario_path"]


def scenario_path(scenario: str) -> str:
    import tbsim.descriptions

    return os.path.join(os.path.dirname(tbsim.descriptions.__file__), SCENARIO_FILES[scenario])


def build_specs(out: str, profile_name: str, only: list[str] | None, seed: int, math: str
                ) -> tuple[list[Any], list[LearningRunSpec]]:
    profile = PROFILES[profile_name]
    exps = experiments(profile)
    if only:
        names = {e.name for e in exps}
        bad = [n for n in only if n not in names]
        if bad:
            raise TbsimError(f"unknown experiment {', '.join(bad)}; known: {', '.join(sorted(names))}")
        exps = [e for e in exps if e.name in only]
    specs = []
    for key, (cfg, runs) in sorted(required_runs(exps).items()):
        d = config_dir(out, cfg)
        os.makedirs(d, exist_ok=True)
        write_json(os.path.join(d, "config.json"), cfg.describe())
        for r in range(runs):
            specs.append(LearningRunSpec(scenario_path(cfg.scenario), r, seed + r,
                                 profile.episodes(cfg.scenario), tuple(sorted(cfg.options().items())),
                                 math, d, 0, False, ()))
    # longest runs first, so the last worker is not left with a long one
    specs.sort(key=lambda s: (-s.episodes, "shooting" not in s.scenario))
    return exps, specs


def run_paper(out: str, *, profile_name: str = "quick", jobs: int | None = None,
              only: list[str] | None = None, seed: int = 1, math: str = "exact",
              progress: bool | None = None, command: str = "tbsim experiment paper") -> dict[str, Any]:
    from tbsim import __version__
    from tbsim.batch.executors import default_jobs
    from tbsim.experiments import plots
    from tbsim.experiments.report import write_report

    if profile_name not in PROFILES:
        raise TbsimError(f"unknown profile {profile_name!r}; choose one of {', '.join(PROFILES)}")
    profile = PROFILES[profile_name]
    os.makedirs(out, exist_ok=True)
    exps, specs = build_specs(out, profile_name, only, seed, math)
    write_json(os.path.join(out, "manifest.json"), {
        "suite": "paper", "profile": profile_name, "seed": seed, "math": math,
        "tbsim_version": __version__, "runs": len(specs), "only": only,
    })
    t0 = time.perf_counter()
    outcomes, failures = run_specs(specs, jobs=jobs, progress=progress)
    elapsed = time.perf_counter() - t0
    if failures:
        f = failures[0]
        first = f.error.strip().splitlines()[0] if f.error.strip() else "unknown error"
        raise TbsimError(f"{len(failures)} of {len(specs)} runs failed; the first, "
                         f"{os.path.basename(f.spec.out_dir or '')} run {f.spec.run}: {first}")
    n_steps = sum(o.steps for o in outcomes)
    n_new = sum(o.new_episodes for o in outcomes)
    n_eps = sum(s.episodes for s in specs)
    can_plot = plots.available()
    claims = []
    grids: dict[str, Any] = {}
    curves: dict[str, Any] = {}
    for e in exps:
        if e.kind == "grid":
            rows = grid_table(out, e, profile)
            write_csv(os.path.join(out, f"{e.name}.csv"), rows)
            cell_runs = {}
            by_name = dict(e.series)
            for g in e.meta["gammas"]:
                for a in e.meta["alphas"]:
                    d = load_config(out, by_name[f"g{g}_a{a}"], e.runs, profile.episodes_interception)
                    cell_runs[(g, a)] = np.array([r.mean() for r in d.returns])
            cl, info = table_claims(e.name, rows, cell_runs)
            claims += cl
            grids[e.name] = {"title": e.title, "rows": rows, "info": info}
            if can_plot:
                plots.plot_grid(os.path.join(out, f"{e.name}.png"), e.title, rows,
                                with_paper=len({r["gamma"] for r in rows}) > 1)
        else:
            rows, sums = curves_table(out, e, profile)
            write_csv(os.path.join(out, f"{e.name}.csv"), rows)
            claims += curve_claims(e.name, sums, profile.tail)
            curves[e.name] = {"title": e.title, "summaries": sums}
            if can_plot:
                plots.plot_curves(os.path.join(out, f"{e.name}.png"), e.title, rows,
                                  f"return per episode ({profile.window}-episode moving average)")
    write_csv(os.path.join(out, "claims.csv"), [c.as_row() for c in claims])
    n_jobs = min(jobs or default_jobs(), max(1, len(specs)))
    estimate = None
    if n_new and elapsed > 0 and profile_name != "full":
        estimate = _full_estimate(specs, outcomes, elapsed, only)
    write_report(os.path.join(out, "REPORT.md"), profile=profile, command=command,
                 elapsed_s=elapsed, n_runs=len(specs), n_episodes=n_eps, n_steps=n_steps,
                 grids=grids, curves=curves, claims=claims, plots=can_plot,
                 full_estimate_s=estimate, version=__version__, math=math, jobs=n_jobs)
    return {"elapsed_s": elapsed, "runs": len(specs), "episodes": n_eps, "new_episodes": n_new,
            "steps": n_steps, "claims": claims, "plots": can_plot, "failures": len(failures)}


def _full_estimate(specs: list[LearningRunSpec], outcomes: list[Any], elapsed: float,
                   only: list[str] | None) -> float | None:
    """Wall time of the full profile, scaled from this run's throughput (steps per wall second)
    and its mean episode length per scenario (early-learning lengths dominate, so this is rough)."""
    steps = sum(o.steps for o in outcomes if o.new_episodes)
    if steps == 0:
        return None
    rate = steps / elapsed
    by_scn: dict[str, list[int]] = {}
    for s, o in zip(specs, outcomes):
        if o.new_episodes:
            acc = by_scn.setdefault("shooting" if "shooting" in s.scenario else "interception",
                                    [0, 0])
            acc[0] += o.steps
            acc[1] += o.new_episodes
    full = PROFILES["full"]
    exps = experiments(full)
    if only:
        exps = [e for e in exps if e.name in only]
    total = 0.0
    for _, (cfg, runs) in required_runs(exps).items():
        st, ep = by_scn.get(cfg.scenario, [0, 0])
        per_ep = st / ep if ep else 60.0
        total += runs * full.episodes(cfg.scenario) * per_ep
    return total / rate
