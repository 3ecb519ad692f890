"""The experiments of Leng & Lim (2011) as data: configurations, profiles and the paper's numbers.

Every experiment is a set of learner configurations (:class:`Config`) run for a number of
independent seeds; configurations shared by several experiments (Table 1's γ = 0.93, α = 0.007
cell is also Fig. 7(b)'s, Fig. 9's and Fig. 11's Sarsa(λ)) run once. Run r of every configuration
uses the same kernel seed (common random numbers: same tile offsets, exploration stream and
episode start states), so comparisons between configurations are not blurred by the seeds.

The paper leaves some choices open (spec §1.6): whether its α is the step per weight or summed
over the tilings, the interception geometry and the shooting goalie. :class:`Choices` holds one
reading of each; :data:`PAPER_CHOICES` are the documented defaults of the paper profiles, settled
by the sensitivity study (the ``sens_*`` experiments, which every profile but ``smoke`` runs on a
reduced grid), and ``--set`` selects any other reading.

Profiles: ``full`` is what ``docs/reproduction`` is made from (sized for one hour on two cores),
``quick`` a few minutes' preview, ``smoke`` seconds, for tests.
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
    "Choices",
    "PAPER_CHOICES",
    "GEOMETRIES",
    "choices_from_sets",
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
    #: "total": alpha is summed over the tilings; "per_weight": alpha per weight
    alpha_mode: str = "total"
    #: names ``setup`` in the key (the geometry's name), so the key stays short
    tag: str = ""
    #: scenario options named by ``tag`` (not spelled out in the key)
    setup: tuple[tuple[str, str], ...] = ()
    #: further scenario/learner options, spelled out in the key, e.g. (("goalie", "patrol"),)
    extra: tuple[tuple[str, str], ...] = ()

    @property
    def key(self) -> str:
        parts = [self.scenario[:5], _SHORT[self.algorithm], _TRACE_SHORT[self.traces],
                 f"a{format_number(self.alpha)}", f"g{format_number(self.gamma)}",
                 f"l{format_number(self.lam)}", f"e{format_number(self.epsilon)}"]
        if self.alpha_mode != "total":
            parts.append("pw")
        if self.tag:
            parts.append(self.tag)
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
        o.update(dict(self.setup))
        o.update(dict(self.extra))
        return o

    def describe(self) -> dict[str, Any]:
        return {"key": self.key, "scenario": self.scenario, "algorithm": self.algorithm,
                "traces": self.traces, "alpha": self.alpha, "alpha_mode": self.alpha_mode,
                "gamma": self.gamma, "lambda": self.lam, "epsilon": self.epsilon,
                "tag": self.tag, "setup": dict(self.setup), "extra": dict(self.extra)}


#: interception geometries of the sensitivity study: name -> (description, scenario options)
GEOMETRIES: dict[str, tuple[str, tuple[tuple[str, str], ...]]] = {
    "near": ("ball (0.30, 0.30) kicked West at 0.5 m/s, player (-0.50, -0.30), 1.0 m apart "
             "(interception.dsc's default)", ()),
    "random": ("as near, launch speed U[0.3, 0.5] m/s and heading 180° ± 20° per episode",
               (("randomise_launch", "true"),)),
    "away": ("as near, the ball kicked East, away from the player", (("launch_heading", "0"),)),
    "far": ("ball (0.90, 0.40) kicked West at 0.5 m/s, player (-1.10, -0.40), 2.15 m apart",
            (("ball_x", "0.9"), ("ball_y", "0.4"), ("player_x", "-1.1"), ("player_y", "-0.4"))),
    "fast": ("as near, the ball kicked at 1.0 m/s (faster than the player's 0.3 m/s)",
             (("launch_speed", "1.0"),)),
}
ALPHA_MODES = ("total", "per_weight")
GOALIES = ("tracking", "patrol")


@dataclass(frozen=True)
class Choices:
    """One reading of what the paper leaves open (spec §1.6)."""

    #: interception: the paper's α summed over the tilings ("total") or per weight
    alpha_mode: str = "total"
    geometry: str = "near"
    #: shooting: the same question for Fig. 6's α
    shooting_alpha_mode: str = "total"
    goalie: str = "tracking"
    #: raw scenario options from ``--set interception.KEY=V`` / ``--set shooting.KEY=V``
    interception: tuple[tuple[str, str], ...] = ()
    shooting: tuple[tuple[str, str], ...] = ()

    def describe(self) -> dict[str, Any]:
        return {"alpha_mode": self.alpha_mode, "geometry": self.geometry,
                "shooting_alpha_mode": self.shooting_alpha_mode, "goalie": self.goalie,
                "interception": dict(self.interception), "shooting": dict(self.shooting)}

    def intercept(self, **kw: Any) -> Config:
        """An interception configuration under these choices."""
        kw.setdefault("alpha_mode", self.alpha_mode)
        geo = kw.pop("geometry", self.geometry)
        return Config("interception", tag=geo, setup=GEOMETRIES[geo][1],
                      extra=self.interception, **kw)

    def shoot(self, **kw: Any) -> Config:
        """A shooting configuration under these choices."""
        kw.setdefault("alpha_mode", self.shooting_alpha_mode)
        goalie = kw.pop("goalie", self.goalie)
        return Config("shooting", tag=goalie, setup=(("goalie", goalie),), extra=self.shooting,
                      **kw)


#: the documented defaults of the paper profiles, chosen on the sensitivity study (3 runs × 600
#: episodes per cell, REPORT.md's sensitivity section has the full-profile numbers):
#: * interception α per weight: under the "total" reading nothing learns within 600 episodes at
#:   the paper's α 0.005–0.007 (every cell stays at the random policy's ≈ −7.7); per weight, α 0.007
#:   learns (−7.7 → −3.5 in the near geometry);
#: * geometry "near": the only geometry where learning at α 0.007 is clear; no geometry gives the
#:   paper's returns (every cell mean lies between −4 and −17, the paper's between −20 and −40);
#: * shooting α total and the patrolling goalie: against the tracking goalie the shooter scores in
#:   2–4 % of the last episodes at any α; against the patrol it learns (about 70 %), and only with
#:   α total does the larger α converge faster, as Fig. 6 says (per weight the order reverses).
PAPER_CHOICES = Choices(alpha_mode="per_weight", geometry="near", shooting_alpha_mode="total",
                        goalie="patrol")

_CHOICE_VALUES = {"alpha_mode": ALPHA_MODES, "shooting_alpha_mode": ALPHA_MODES,
                  "geometry": tuple(GEOMETRIES), "goalie": GOALIES}


def choices_from_sets(sets: dict[str, str], base: Choices = PAPER_CHOICES) -> Choices:
    """``--set`` for the paper suite: alpha_mode, shooting_alpha_mode, geometry, goalie, or a raw
    scenario option as ``interception.KEY`` / ``shooting.KEY``."""
    from dataclasses import replace

    from tbsim.errors import TbsimError

    kw: dict[str, Any] = {}
    raw: dict[str, list[tuple[str, str]]] = {"interception": [], "shooting": []}
    for k, v in sets.items():
        if k in _CHOICE_VALUES:
            v = v.strip().lower().replace("-", "_")
            if v not in _CHOICE_VALUES[k]:
                raise TbsimError(f"--set {k}={v}: expected one of {', '.join(_CHOICE_VALUES[k])}")
            kw[k] = v
        elif "." in k and k.split(".", 1)[0] in raw and k.split(".", 1)[1]:
            raw[k.split(".", 1)[0]].append((k.split(".", 1)[1], v.strip()))
        else:
            raise TbsimError(f"--set {k}: the paper suite takes alpha_mode, shooting_alpha_mode, "
                             "geometry, goalie, interception.KEY or shooting.KEY")
    for scn, items in raw.items():
        if items:
            kw[scn] = tuple(sorted(dict(getattr(base, scn) + tuple(items)).items()))
    return replace(base, **kw)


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
    #: the sensitivity study: runs per cell and episodes per run (0 runs: not run)
    sens_runs: int
    sens_episodes: int
    #: size and expected time, for the help text
    about: str = ""
    #: Table 1's rows (γ) to run, and the geometries of the sensitivity study
    table_gammas: tuple[float, ...] = TABLE1_GAMMAS
    sens_geometries: tuple[str, ...] = tuple(GEOMETRIES)

    def episodes(self, scenario: str) -> int:
        return self.episodes_shooting if scenario == "shooting" else self.episodes_interception


PROFILES = {
    "quick": Profile("quick", 250, 250, 2, 5, 25, 50, 2, 250,
                     "250 episodes, 2 runs per Table 1 cell, 5 per curve, sensitivity study "
                     "2 runs x 250 episodes; about 2-3 min"),
    #: sized for <= 1 h on 2 cores at 2 x the compiled build's speed of 2026-12-24, assuming (as
    #: a conservative bound) 700 interception episodes of 78 steps per second per core: 30 x 2000
    #: episodes for 51 configurations and the study's 4 x 1000 for 87 more, 3.4 M episodes,
    #: about 40 min (2000-episode runs measured 39-47 steps per episode, so likely less)
    "full": Profile("full", 2000, 2000, 30, 30, 50, 200, 4, 1000,
                    "2000 episodes, 30 runs per Table 1 cell and curve, sensitivity study "
                    "4 runs x 1000 episodes; at most about 40 min (3.4 M episodes)"),
    #: for tests: seconds, not minutes
    "smoke": Profile("smoke", 12, 12, 2, 2, 4, 4, 1, 12, "12 episodes, 2 runs; seconds (for tests)",
                     table_gammas=(0.93,), sens_geometries=("near",)),
}

#: the reduced grid of the sensitivity study: Table 1's corners and the paper's best cell
SENS_ALPHAS = (0.001, 0.007, 0.02)
SENS_GAMMAS = (0.99, 0.93, 0.91)
SENS_SHOOTING_ALPHAS = (0.05, 0.15)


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
    #: episodes per run (0: the profile's for the scenario)
    episodes: int = 0


def _grid(name: str, title: str, c: Choices, alphas: tuple[float, ...],
          gammas: tuple[float, ...], runs: int, episodes: int = 0, **meta: Any) -> Experiment:
    cells = tuple((f"g{g}_a{a}", c.intercept(alpha=a, gamma=g)) for g in gammas for a in alphas)
    return Experiment(name, title, cells, runs, kind="grid", episodes=episodes,
                      meta={"alphas": alphas, "gammas": gammas, **meta})


def sensitivity_experiments(profile: Profile, c: Choices) -> list[Experiment]:
    """The sensitivity study: a reduced Table 1 under every reading of α and every geometry, and
    Fig. 6's extreme α under both goalies and both readings of α."""
    from dataclasses import replace

    out: list[Experiment] = []
    if profile.sens_runs <= 0:
        return out
    for geo in profile.sens_geometries:
        for mode in ALPHA_MODES:
            cc = replace(c, geometry=geo, alpha_mode=mode)
            out.append(_grid(f"sens_{geo}_{mode}", f"sensitivity: {geo} geometry, α {mode}", cc,
                             SENS_ALPHAS, SENS_GAMMAS, profile.sens_runs, profile.sens_episodes,
                             study="interception", geometry=geo, alpha_mode=mode))
    for goalie in GOALIES:
        for mode in ALPHA_MODES:
            out.append(Experiment(
                f"sens_shoot_{goalie}_{mode}", f"sensitivity: shooting, {goalie} goalie, α {mode}",
                tuple((f"α = {a}", c.shoot(alpha=a, goalie=goalie, alpha_mode=mode))
                      for a in SENS_SHOOTING_ALPHAS),
                profile.sens_runs, episodes=profile.sens_episodes,
                meta={"study": "shooting", "goalie": goalie, "alpha_mode": mode}))
    return out


def experiments(profile: Profile, c: Choices = PAPER_CHOICES) -> list[Experiment]:
    """Every experiment of the paper, the extension and the sensitivity study for a profile."""
    out: list[Experiment] = [_grid(
        "table1", "Table 1 / Fig. 7(a): interception, Sarsa(λ) replacing, λ 0.9, ε 0.1, α × γ",
        c, TABLE1_ALPHAS, profile.table_gammas, profile.runs_table, alpha_mode=c.alpha_mode)]
    ic = c.intercept
    out.append(Experiment(
        "fig6", f"Fig. 6: shooting ({c.goalie} goalie), Sarsa(λ) replacing, γ 0.93, λ 0.9, ε 0.1",
        tuple((f"α = {a}", c.shoot(alpha=a)) for a in (0.05, 0.10, 0.15)),
        profile.runs_figures,
    ))
    out.append(Experiment(
        "fig7b", "Fig. 7(b): interception, γ 0.93, λ 0.9, ε 0.1",
        tuple((f"α = {a}", ic(alpha=a)) for a in (0.005, 0.007, 0.01)),
        profile.runs_figures,
    ))
    out.append(Experiment(
        "fig9", "Fig. 9: interception, on- vs off-policy, replacing traces",
        (
            ("Sarsa(λ) α 0.007", ic(alpha=0.007)),
            ("Watkins's Q(λ) α 0.01", ic(algorithm="watkins", alpha=0.01)),
            ("naive Q(λ) α 0.005", ic(algorithm="naive", alpha=0.005)),
        ),
        profile.runs_figures,
    ))
    out.append(Experiment(
        "fig11", "Fig. 11: interception, Sarsa(λ) trace types",
        (
            ("no traces α 0.005 γ 0.93", ic(traces="none", alpha=0.005, lam=0.0)),
            ("replacing α 0.007 γ 0.93", ic(alpha=0.007)),
            ("accumulating α 0.007 γ 0.91", ic(traces="accumulating", alpha=0.007, gamma=0.91)),
        ),
        profile.runs_figures,
    ))
    ext = " (extension: not in the paper; α 0.007, γ 0.93, untuned)"
    out.append(Experiment(
        "ext_fig9", "Fig. 9 with Peng's Q(λ) and true online Sarsa(λ)" + ext,
        (
            ("Sarsa(λ) α 0.007", ic(alpha=0.007)),
            ("Watkins's Q(λ) α 0.01", ic(algorithm="watkins", alpha=0.01)),
            ("Peng's Q(λ) α 0.007", ic(algorithm="peng", alpha=0.007)),
            ("true online Sarsa(λ) α 0.007", ic(algorithm="true_online", traces="dutch",
                                               alpha=0.007)),
        ),
        profile.runs_figures,
    ))
    out.append(Experiment(
        "ext_fig11", "Fig. 11 with Peng's Q(λ) trace types and true online Sarsa(λ)" + ext,
        (
            ("Peng's Q(λ) no traces α 0.007", ic(algorithm="peng", traces="none", alpha=0.007,
                                                 lam=0.0)),
            ("Peng's Q(λ) replacing α 0.007", ic(algorithm="peng", alpha=0.007)),
            ("Peng's Q(λ) accumulating α 0.007", ic(algorithm="peng", traces="accumulating",
                                                    alpha=0.007)),
            ("true online Sarsa(λ) dutch α 0.007", ic(algorithm="true_online", traces="dutch",
                                                     alpha=0.007)),
        ),
        profile.runs_figures,
    ))
    return out + sensitivity_experiments(profile, c)


def required_runs(exps: list[Experiment], profile: Profile
                  ) -> dict[str, tuple[Config, int, int]]:
    """Unique configurations with the runs and episodes each needs (the most any experiment
    asks: an analysis reads the first runs and episodes of a configuration)."""
    need: dict[str, tuple[Config, int, int]] = {}
    for e in exps:
        for _, c in e.series:
            prev = need.get(c.key)
            eps = episodes_of(e, c, profile)
            need[c.key] = (c, max(e.runs, prev[1] if prev else 0), max(eps, prev[2] if prev else 0))
    return need


def episodes_of(e: Experiment, c: Config, profile: Profile) -> int:
    """Episodes per run that experiment ``e`` analyses for configuration ``c``."""
    return e.episodes or profile.episodes(c.scenario)
