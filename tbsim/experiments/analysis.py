"""From per-run CSV files to the paper's tables and curves, with statistics.

Statistics used (spec ``learning.md`` §1.5): a learning curve is the across-run mean of each run's
trailing moving average of the episode return, with ±1 standard error; a Table 1 cell is the
across-run mean of each run's mean return over all episodes (and, separately, over the final
``tail`` episodes), with a 95% Student-t confidence interval.
"""

from __future__ import annotations

import csv
import os
from collections import Counter
from dataclasses import dataclass
from typing import Any

import numpy as np

from tbsim.experiments.paper import PAPER_TABLE1, TABLE1_ALPHAS, Config, Experiment, Profile, \
    episodes_of
from tbsim.experiments.results import format_number, read_rows, run_paths
from tbsim.experiments.stats import curve_stats, mean_ci, roughness

__all__ = ["RunData", "load_config", "grid_table", "curves_table", "SeriesSummary", "summarise"]


@dataclass
class RunData:
    """One configuration's runs: returns, steps and outcomes per episode."""

    config: Config
    returns: list[np.ndarray]
    steps: list[np.ndarray]
    outcomes: list[list[str]]

    @property
    def n(self) -> int:
        return len(self.returns)


def config_dir(out: str, config: Config) -> str:
    return os.path.join(out, "configs", config.key)


def load_config(out: str, config: Config, runs: int, episodes: int) -> RunData:
    """The first ``runs`` complete runs of ``config`` (each truncated to ``episodes``)."""
    d = config_dir(out, config)
    rets, steps, outs = [], [], []
    for r in range(runs):
        rows = read_rows(run_paths(d, r)["csv"])
        if len(rows) < episodes:
            continue
        rows = rows[:episodes]
        rets.append(np.array([float(x["reward"]) for x in rows]))
        steps.append(np.array([int(x["steps"]) for x in rows]))
        outs.append([x["outcome"] for x in rows])
    return RunData(config, rets, steps, outs)


@dataclass
class SeriesSummary:
    label: str
    data: RunData
    mean_all: tuple[float, float, float, float]  # mean, se, lo, hi of per-run mean return
    mean_tail: tuple[float, float, float, float]
    mean_early: tuple[float, float, float, float]  # first tail episodes
    rough: np.ndarray  # per-run roughness over the second half
    success: float  # share of episodes ending in the scenario's success outcome
    success_tail: float
    mean_steps: float

    def per_run(self, what: str, tail: int) -> np.ndarray:
        if what == "all":
            return np.array([r.mean() for r in self.data.returns])
        if what == "tail":
            return np.array([r[-tail:].mean() for r in self.data.returns])
        if what == "early":
            return np.array([r[:tail].mean() for r in self.data.returns])
        if what == "rough":
            return self.rough
        raise ValueError(what)


SUCCESS = {"shooting": "goal", "interception": "intercept"}


def summarise(label: str, data: RunData, tail: int) -> SeriesSummary:
    if data.n == 0:
        nan = (float("nan"),) * 4
        return SeriesSummary(label, data, nan, nan, nan, np.array([]), float("nan"),
                             float("nan"), float("nan"))
    all_means = [r.mean() for r in data.returns]
    tail_means = [r[-tail:].mean() for r in data.returns]
    early = [r[:tail].mean() for r in data.returns]
    rough = np.array([roughness(r[len(r) // 2:]) for r in data.returns])
    ok = SUCCESS[data.config.scenario]
    flat = [o for run in data.outcomes for o in run]
    flat_tail = [o for run in data.outcomes for o in run[-tail:]]
    return SeriesSummary(
        label, data, mean_ci(all_means), mean_ci(tail_means), mean_ci(early), rough,
        Counter(flat)[ok] / len(flat), Counter(flat_tail)[ok] / len(flat_tail),
        float(np.mean([s.mean() for s in data.steps])),
    )


def grid_table(out: str, exp: Experiment, profile: Profile) -> list[dict[str, Any]]:
    """Rows of a Table 1 style grid (one per γ, α cell)."""
    rows = []
    by_name = dict(exp.series)
    for g in exp.meta["gammas"]:
        for a in exp.meta["alphas"]:
            cfg = by_name[f"g{g}_a{a}"]
            episodes = episodes_of(exp, cfg, profile)
            s = summarise(f"g{g}_a{a}", load_config(out, cfg, exp.runs, episodes),
                          min(profile.tail, episodes))
            rows.append({
                "gamma": g, "alpha": a, "runs": s.data.n,
                "mean_return": s.mean_all[0], "se": s.mean_all[1],
                "ci95_low": s.mean_all[2], "ci95_high": s.mean_all[3],
                "mean_return_last": s.mean_tail[0], "se_last": s.mean_tail[1],
                "mean_steps": s.mean_steps, "paper": PAPER_TABLE1[g][TABLE1_ALPHAS.index(a)],
            })
    return rows


def curves_table(out: str, exp: Experiment, profile: Profile
                 ) -> tuple[list[dict[str, Any]], list[SeriesSummary]]:
    """Learning-curve rows (series, episode, mean, se, runs) and per-series summaries."""
    rows: list[dict[str, Any]] = []
    sums: list[SeriesSummary] = []
    for label, cfg in exp.series:
        episodes = episodes_of(exp, cfg, profile)
        data = load_config(out, cfg, exp.runs, episodes)
        sums.append(summarise(label, data, min(profile.tail, episodes)))
        if data.n == 0:
            continue
        mean, se, n = curve_stats(data.returns, profile.window)
        for ep in range(mean.size):
            rows.append({"series": label, "config": cfg.key, "episode": ep,
                         "mean_return_ma": mean[ep], "se": se[ep], "runs": n})
    return rows, sums


def write_csv(path: str, rows: list[dict[str, Any]]) -> None:
    if not rows:
        with open(path, "w", encoding="utf-8") as f:
            f.write("")
        return
    fields = list(rows[0])
    with open(path, "w", newline="", encoding="utf-8") as f:
        w = csv.DictWriter(f, fieldnames=fields, lineterminator="\n")
        w.writeheader()
        for r in rows:
            w.writerow({k: (format_number(v) if isinstance(v, float) and v == v else
                            ("" if isinstance(v, float) else v)) for k, v in r.items()})
