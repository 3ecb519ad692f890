"""``tbsim experiment paper``: run every configuration the paper's experiments need, then write
the tables, curves, plots and ``REPORT.md``.

Output directory::

    manifest.json                      profile, seeds, choices, tbsim version
    configs/<key>/config.json          one learner configuration
    configs/<key>/runs/runNNN.csv      its runs (one row per episode; runNNN.json once complete)
    table1.csv                         Table 1 (ours, with the paper's values)
    fig6.csv, fig7b.csv, fig9.csv, fig11.csv   learning curves
    ext_fig9.csv, ext_fig11.csv        the extension: Peng's Q(λ), true online Sarsa(λ)
    sens_*.csv, sensitivity.csv        the sensitivity study over the open choices
    *.png                              plots (with matplotlib)
    claims.csv, REPORT.md              the paper's claims, tested
    extension_claims.csv               the extension's findings
    TIMING.md                          wall time, throughput and the full-profile estimate

Everything but TIMING.md is a function of the runs, so a rerun (or a resumed run) rewrites it byte
for byte. Runs already complete in the directory are not run again, so an interrupted command can
simply be started again (runs are resumed whole).
"""

from __future__ import annotations

import os
import time
from typing import Any

import numpy as np

from tbsim.errors import TbsimError
from tbsim.experiments.analysis import config_dir, curves_table, grid_table, load_config, write_csv
from tbsim.experiments.claims import curve_claims, table_claims
from tbsim.experiments.paper import PAPER_CHOICES, PROFILES, SCENARIO_FILES, Choices, Profile, \
    choices_from_sets, episodes_of, experiments, required_runs
from tbsim.experiments.parallel import run_specs
from tbsim.experiments.results import write_json
from tbsim.experiments.runner import LearningRunSpec

__all__ = ["run_paper", "scenario_path"]


def scenario_path(scenario: str) -> str:
    import tbsim.descriptions

    return os.path.join(os.path.dirname(tbsim.descriptions.__file__), SCENARIO_FILES[scenario])


def select(profile: Profile, only: list[str] | None, choices: Choices) -> list[Any]:
    """The profile's experiments, or those named in ``only`` (a name ending in ``*`` is a prefix:
    ``sens_*`` is the whole sensitivity study)."""
    exps = experiments(profile, choices)
    if not only:
        return exps
    names = {e.name for e in exps}
    bad = [n for n in only if n not in names and not
           (n.endswith("*") and any(m.startswith(n[:-1]) for m in names))]
    if bad:
        raise TbsimError(f"unknown experiment {', '.join(bad)}; known: {', '.join(sorted(names))}")
    return [e for e in exps if e.name in only or
            any(n.endswith("*") and e.name.startswith(n[:-1]) for n in only)]


def build_specs(out: str, profile: Profile, exps: list[Any], seed: int, math: str
                ) -> list[LearningRunSpec]:
    specs = []
    for key, (cfg, runs, episodes) in sorted(required_runs(exps, profile).items()):
        d = config_dir(out, cfg)
        os.makedirs(d, exist_ok=True)
        write_json(os.path.join(d, "config.json"), cfg.describe())
        for r in range(runs):
            specs.append(LearningRunSpec(scenario_path(cfg.scenario), r, seed + r, episodes,
                                         tuple(sorted(cfg.options().items())), math, d, 0,
                                         False, ()))
    # longest runs first, so the last worker is not left with a long one
    specs.sort(key=lambda s: (-s.episodes, "shooting" not in s.scenario))
    return specs


def run_paper(out: str, *, profile_name: str = "quick", jobs: int | None = None,
              only: list[str] | None = None, seed: int = 1, math: str = "exact",
              progress: bool | None = None, command: str = "tbsim experiment paper",
              sets: dict[str, str] | None = None, backend: str = "process",
              address: str | None = None) -> dict[str, Any]:
    """Run what the profile's experiments need (reusing complete runs), then write the tables,
    curves, plots and REPORT.md; timings go to TIMING.md only, so that a rerun reproduces every
    other file byte for byte."""
    from tbsim import __version__
    from tbsim.batch.executors import default_jobs
    from tbsim.experiments import plots
    from tbsim.experiments.report import sensitivity_rows, write_report, write_timing

    if profile_name not in PROFILES:
        raise TbsimError(f"unknown profile {profile_name!r}; choose one of {', '.join(PROFILES)}")
    profile = PROFILES[profile_name]
    os.makedirs(out, exist_ok=True)
    choices = choices_from_sets(sets or {}, PAPER_CHOICES)
    exps = select(profile, only, choices)
    specs = build_specs(out, profile, exps, seed, math)
    write_json(os.path.join(out, "manifest.json"), {
        "suite": "paper", "profile": profile_name, "seed": seed, "math": math,
        "tbsim_version": __version__, "runs": len(specs), "only": only,
        "choices": choices.describe(), "sets": dict(sorted((sets or {}).items())),
    })
    t0 = time.perf_counter()
    outcomes, failures = run_specs(specs, jobs=jobs, progress=progress, backend=backend,
                                    address=address)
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
    ext_claims: list[Any] = []
    grids: dict[str, Any] = {}
    curves: dict[str, Any] = {}
    for e in exps:
        sens = e.name.startswith("sens_")
        if e.kind == "grid":
            rows = grid_table(out, e, profile)
            write_csv(os.path.join(out, f"{e.name}.csv"), rows)
            by_name = dict(e.series)
            cell_runs = {}
            for g in e.meta["gammas"]:
                for a in e.meta["alphas"]:
                    cfg = by_name[f"g{g}_a{a}"]
                    d = load_config(out, cfg, e.runs, episodes_of(e, cfg, profile))
                    cell_runs[(g, a)] = np.array([r.mean() for r in d.returns])
            cl, info = table_claims(e.name, rows, cell_runs)
            if not sens:
                claims += cl
            grids[e.name] = {"title": e.title, "rows": rows, "info": info, "claims": cl,
                             "meta": e.meta, "runs": e.runs, "episodes": e.episodes}
            if can_plot and not sens:
                plots.plot_grid(os.path.join(out, f"{e.name}.png"), e.title, rows,
                                with_paper=len({r["gamma"] for r in rows}) > 1)
        else:
            rows, sums = curves_table(out, e, profile)
            tail = min(profile.tail, e.episodes or profile.tail)
            write_csv(os.path.join(out, f"{e.name}.csv"), rows)
            cl = curve_claims(e.name, sums, tail)
            if e.name.startswith("ext_"):
                ext_claims += cl
            elif not sens:
                claims += cl
            curves[e.name] = {"title": e.title, "summaries": sums, "claims": cl, "meta": e.meta,
                              "tail": tail}
            if can_plot and not sens:
                plots.plot_curves(os.path.join(out, f"{e.name}.png"), e.title, rows,
                                  f"return per episode ({profile.window}-episode moving average)")
    write_csv(os.path.join(out, "claims.csv"), [c.as_row() for c in claims])
    if ext_claims:
        write_csv(os.path.join(out, "extension_claims.csv"), [c.as_row() for c in ext_claims])
    sens_rows = sensitivity_rows(grids)
    if sens_rows:
        write_csv(os.path.join(out, "sensitivity.csv"), sens_rows)
    n_jobs = min(jobs or default_jobs(), max(1, len(specs)))
    estimate = None
    if n_new and elapsed > 0 and profile_name != "full":
        estimate = _full_estimate(specs, outcomes, elapsed, only, choices)
    canonical = " ".join(["tbsim experiment paper", f"--profile {profile_name}"]
                         + ([f"--only {','.join(only)}"] if only else [])
                         + [f"--set {k}={v}" for k, v in sorted((sets or {}).items())]
                         + ["--out DIR"])
    write_report(os.path.join(out, "REPORT.md"), profile=profile, command=canonical,
                 n_runs=len(specs), n_episodes=n_eps, grids=grids, curves=curves,
                 claims=claims, plots=can_plot, version=__version__, math=math,
                 choices=choices)
    write_timing(os.path.join(out, "TIMING.md"), command=command, elapsed_s=elapsed,
                 n_runs=len(specs), n_new=n_new, n_steps=n_steps, jobs=n_jobs,
                 full_estimate_s=estimate)
    return {"elapsed_s": elapsed, "runs": len(specs), "episodes": n_eps, "new_episodes": n_new,
            "steps": n_steps, "claims": claims, "plots": can_plot, "failures": len(failures),
            "full_estimate_s": estimate}


def _full_estimate(specs: list[LearningRunSpec], outcomes: list[Any], elapsed: float,
                   only: list[str] | None, choices: Choices) -> float | None:
    """Wall time of the full profile, scaled from this run's throughput (steps per wall second)
    and its mean episode length per configuration key (falling back to the scenario's), so a
    short run's long early episodes make it conservative."""
    steps = sum(o.steps for o in outcomes if o.new_episodes)
    if steps == 0:
        return None
    rate = steps / elapsed
    by_key: dict[str, list[int]] = {}
    by_scn: dict[str, list[int]] = {}
    for s, o in zip(specs, outcomes):
        if o.new_episodes:
            for acc in (by_key.setdefault(os.path.basename(s.out_dir or ""), [0, 0]),
                        by_scn.setdefault("shooting" if "shooting" in s.scenario
                                          else "interception", [0, 0])):
                acc[0] += o.steps
                acc[1] += o.new_episodes
    full = PROFILES["full"]
    exps = select(full, only, choices)
    total = 0.0
    for key, (cfg, runs, episodes) in required_runs(exps, full).items():
        st, ep = by_key.get(key) or by_scn.get(cfg.scenario, [0, 0])
        per_ep = st / ep if ep else 100.0
        total += runs * episodes * per_ep
    return total / rate
