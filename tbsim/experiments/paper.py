"""The experiments of Leng & Lim (2011) as data: configurations, profiles and the paper's numbers.

Every experiment is a set of learner configurations (:class:`Config`) run for a number of
independent seeds; configurations shared by several experiments (Table 1's γ = 0.93, α = 0.007
cell is also Fig. 7(b)'s, Fig. 9's and Fig. 11's Sarsa(λ)) run once. Run r of every configuration
uses the same kernel seed (common random numbers: same tile offsets, exploration stream and
episode start states), so comparisons between configurations are not blurred by the seeds.

Step-size convention (spec §1.6). The paper's α is read as ``alpha_total`` (the per-weight step
is α / 8 for 8 tilings). The spec asks for a ×n sensitivity check: every interception experiment
is also run with the paper's α as the *per-weight* step (8× larger), labelled ``per_weight``.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from tbsim.experiments.results import format_number

__all__ = [
    "Config",
    "Profile",
    "PROFILES",
    "Experiment",
    "experiments",
    "PAPER_TABLE1",
    "TABLE1_ALPHAS",
    "TABLE1_GAMMAS",
]

TABLE1_ALPHAS = (0.001, 0.003, 0.005, 0.007, 0.01, 0.013, 0.015, 0.02)
TABLE1_GAMMAS = (0.99, 0.97, 0.95, 0.93, 0.91)

#: the paper's Table 1 (PAPER): average rewards for interception, rows γ, columns α
PAPER_TABLE1 = {
    0.99: (-30.58, -39.18, -31.84, -29.17, -29.47, -32.48, -33.25, -35.64),
    0.97: (-39.5, -30.89, -27.36, -25.47, -29.06, -28.11, -29.24, -30.49),
    0.95: (-26.14, -25.57, -23.54, -24.82, -24.46, -24.95, -25.01, -26.15),
    0.93: (-24.48, -25.98, -21.62, -20.53, -26.58, -22.09, -25.17, -24.3),
    0.91: (-37.37, -23.11, -22.63, -27.27, -33.14, -25.4, -24.48, -28.89),
}

SCENARIO_FILES = {"shooting": "shooting.dsc", "interception": "interception.dsc"}

_SHORT = {"sarsa": "sarsa", "watkins": "watkins", "naive": "naive", "peng": "peng",
          "true_online": "tos"}
_TRACE_SHORT = {"replacing": "rep", "accumulating": "acc", "none": "none",
                "replacing-clear": "repc", "dutch": "dutch"}


@dataclass(frozen=True)
class Config:
    """One learner configuration of one scenario."""

    scenario: str
    algorithm: str = "sarsa"
    traces: str = "replacing"
    alpha: float = 0.007
    gamma: float = 0.93
    lam: float = 0.9
    epsilon: float = 0.1
    #: "total": alpha is summed over the tilings (DEFAULT); "per_weight": alpha per weight
    alpha_mode: str = "total"
    #: further scenario/learner options, e.g. (("goalie", "patrol"),)
    extra: tuple[tuple[str, str], ...] = ()

    @property
    def key(self) -> str:
        parts = [self.scenario[:5], _SHORT[self.algorithm], _TRACE_SHORT[self.traces],
                 f"a{format_number(self.alpha)}", f"g{format_number(self.gamma)}",
                 f"l{format_number(self.lam)}", f"e{format_number(self.epsilon)}"]
        if self.alpha_mode != "total":
            parts.append("pw")
        parts += [f"{k}-{v}" for k, v in self.extra]
        return "_".join(parts)

    def options(self) -> dict[str, str]:
        o = {
            "algorithm": self.algorithm,
            "traces": self.traces,
            "gamma": repr(self.gamma),
            "lambda": repr(self.lam),
            "epsilon": repr(self.epsilon),
        }
        o["alpha" if self.alpha_mode == "total" else "alpha_per_weight"] = repr(self.alpha)
        o.update(dict(self.extra))
        return o

    def describe(self) -> dict[str, Any]:
        return {"key": self.key, "scenario": self.scenario, "algorithm": self.algorithm,
                "traces": self.traces, "alpha": self.alpha, "alpha_mode": self.alpha_mode,
                "gamma": self.gamma, "lambda": self.lam, "epsilon": self.epsilon,
                "extra": dict(self.extra)}


@dataclass(frozen=True)
class Profile:
    """How much to run: episodes per run and runs (seeds) per configuration."""

    name: str
    episodes_interception: int
    episodes_shooting: int
    runs_table: int
    runs_figures: int
    #: moving-average window of the learning curves, and the "final" tail for end-of-run means
    window: int
    tail: int
    #: also run the ×8 step-size check over the whole Table 1 grid (else only the γ = 0.93 row)
    per_weight_full_grid: bool

    def episodes(self, scenario: str) -> int:
        return self.episodes_shooting if scenario == "shooting" else self.episodes_interception


PROFILES = {
    "quick": Profile("quick", 250, 250, 2, 5, 25, 50, False),
    "full": Profile("full", 2000, 2000, 30, 30, 50, 200, True),
    #: for tests: seconds, not minutes
    "smoke": Profile("smoke", 12, 12, 2, 2, 4, 4, False),
}


@dataclass(frozen=True)
class Experiment:
    """A figure or table: named series of configurations, and how many runs each needs."""

    name: str
    title: str
    series: tuple[tuple[str, Config], ...]
    runs: int
    kind: str = "curves"  # "curves" or "grid"
    notes: str = ""
    meta: dict[str, Any] = field(default_factory=dict)


def _interception(**kw: Any) -> Config:
    return Config("interception", **kw)


def experiments(profile: Profile) -> list[Experiment]:
    """Every experiment of the paper (and the spec's supplementary checks) for a profile."""
    out: list[Experiment] = []
    for mode, label in (("total", ""), ("per_weight", "_per_weight")):
        grid_gammas = TABLE1_GAMMAS if (mode == "total" or profile.per_weight_full_grid) else (0.93,)
        cells = tuple(
            (f"g{g}_a{a}", _interception(alpha=a, gamma=g, alpha_mode=mode))
            for g in grid_gammas for a in TABLE1_ALPHAS
        )
        out.append(Experiment(
            "table1" + label,
            "Table 1 / Fig. 7(a): interception, Sarsa(λ) replacing, λ 0.9, ε 0.1, α × γ"
            + (" — α per weight (×8 check)" if mode != "total" else ""),
            cells, profile.runs_table, kind="grid",
            meta={"alphas": TABLE1_ALPHAS, "gammas": grid_gammas, "alpha_mode": mode},
        ))
    out.append(Experiment(
        "fig6", "Fig. 6: shooting, Sarsa(λ) replacing, γ 0.93, λ 0.9, ε 0.1",
        tuple((f"α = {a}", Config("shooting", alpha=a)) for a in (0.05, 0.10, 0.15)),
        profile.runs_figures,
    ))
    out.append(Experiment(
        "fig6_patrol", "Fig. 6 with the patrolling goalie (supplementary)",
        tuple((f"α = {a}", Config("shooting", alpha=a, extra=(("goalie", "patrol"),)))
              for a in (0.05, 0.10, 0.15)),
        profile.runs_figures,
    ))
    for mode, label in (("total", ""), ("per_weight", "_per_weight")):
        suffix = " — α per weight (×8 check)" if mode != "total" else ""
        out.append(Experiment(
            "fig7b" + label, "Fig. 7(b): interception, γ 0.93, λ 0.9, ε 0.1" + suffix,
            tuple((f"α = {a}", _interception(alpha=a, alpha_mode=mode))
                  for a in (0.005, 0.007, 0.01)),
            profile.runs_figures,
        ))
        out.append(Experiment(
            "fig9" + label, "Fig. 9: interception, on- vs off-policy, replacing traces" + suffix,
            (
                ("Sarsa(λ) α 0.007", _interception(alpha=0.007, alpha_mode=mode)),
                ("Watkins's Q(λ) α 0.01", _interception(algorithm="watkins", alpha=0.01,
                                                         alpha_mode=mode)),
                ("naive Q(λ) α 0.005", _interception(algorithm="naive", alpha=0.005,
                                                      alpha_mode=mode)),
            ),
            profile.runs_figures,
        ))
        out.append(Experiment(
            "fig11" + label, "Fig. 11: interception, Sarsa(λ) trace types" + suffix,
            (
                ("no traces α 0.005 γ 0.93", _interception(traces="none", alpha=0.005, lam=0.0,
                                                            alpha_mode=mode)),
                ("replacing α 0.007 γ 0.93", _interception(alpha=0.007, alpha_mode=mode)),
                ("accumulating α 0.007 γ 0.91", _interception(traces="accumulating", alpha=0.007,
                                                               gamma=0.91, alpha_mode=mode)),
            ),
            profile.runs_figures,
        ))
    return out


def required_runs(exps: list[Experiment]) -> dict[str, tuple[Config, int]]:
    """Unique configurations and the number of runs each needs (the most any experiment asks)."""
    need: dict[str, tuple[Config, int]] = {}
    for e in exps:
        for _, c in e.series:
            prev = need.get(c.key)
            need[c.key] = (c, max(e.runs, prev[1] if prev else 0))
    return need
