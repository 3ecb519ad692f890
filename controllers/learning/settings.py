"""The learner's settings, read from a control system's ``options`` (dictionary + ``--set``).

======================  ==========================  =============================================
key                     default                      meaning
======================  ==========================  =============================================
algorithm               sarsa                        sarsa | watkins | naive | peng | true_online
traces                  replacing (dutch for         accumulating | replacing | replacing_clear |
                        true_online)                 none (= λ 0)
alpha                   per controller (shooter      the paper's α = step size summed over the
                        0.1, interceptor 0.007)      tilings (``alpha_total``; per weight α/n)
alpha_per_weight        —                            the per-weight step size instead (wins over
                                                     alpha when both are given)
gamma                   0.93                         discount
lambda                  0.9                          trace decay
epsilon                 0.1                          ε-greedy exploration
tilings                 8                            number of tilings of the 8×8×10×10 grid
offsets                 random                       random | stratified | tiles3 (tile offsets)
zmin                    0.01                         traces below this are dropped
bootstrap_on_truncation true                         bootstrap at the time cap
decision_interval       1                            simulation steps per decision (SMDP)
learning                true                         false: greedy, no updates (evaluation)
learner                 CLASS@ROBOT_ID               name of the learner in this process's store
load_weights            —                            .npz to start from (tbsim.learning format)
save_weights            —                            .npz written at the end of each trial
======================  ==========================  =============================================

Defaults are the spec's (``learning.md`` §1.6) where the paper is silent.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass
from typing import Any

from tbsim.errors import TbsimError
from tbsim.plugins.options import Option
from tbsim.scenarios.options import OptionReader

__all__ = ["ALGORITHMS", "TRACES", "LearnerSettings", "learner_options", "read_settings"]

#: accepted spellings -> canonical algorithm name of :mod:`tbsim.learning`
ALGORITHMS = {
    "sarsa": "sarsa",
    "sarsa_lambda": "sarsa",
    "watkins": "watkins",
    "watkins_q_lambda": "watkins",
    "naive": "naive",
    "naive_q_lambda": "naive",
    "peng": "peng",
    "peng_q_lambda": "peng",
    "true_online": "true_online",
    "true_online_sarsa": "true_online",
    "true_online_sarsa_lambda": "true_online",
}

TRACES = {
    "accumulating": "accumulating",
    "replacing": "replacing",
    "replacing_clear": "replacing-clear",
    "replacing_clearing": "replacing-clear",
    "none": "none",
    "dutch": "dutch",
}

OFFSETS = {"random": "random", "stratified": "stratified", "tiles3": "tiles3"}


@dataclass(frozen=True)
class LearnerSettings:
    algorithm: str
    traces: str
    alpha_total: float | None
    alpha_per_weight: float | None
    gamma: float
    lam: float
    epsilon: float
    tilings: int
    offsets: str
    zmin: float
    bootstrap_on_truncation: bool
    decision_interval: int
    learning: bool
    learner: str | None
    load_weights: str | None
    save_weights: str | None

    def signature(self) -> dict[str, Any]:
        """What must match for a stored learner to be reused (everything but file names)."""
        d = asdict(self)
        for k in ("learning", "learner", "load_weights", "save_weights"):
            d.pop(k)
        return d

    def step_size(self) -> float:
        """The per-weight step size the agent classes take."""
        if self.alpha_per_weight is not None:
            return self.alpha_per_weight
        assert self.alpha_total is not None
        return self.alpha_total / self.tilings


def learner_options(default_alpha: float) -> tuple[Option, ...]:
    """The options :func:`read_settings` reads, as a learning controller declares them."""
    return (
        Option("algorithm", "choice", "sarsa", "TD(λ) algorithm", choices=tuple(ALGORITHMS)),
        Option("traces", "choice", "replacing", "eligibility traces (dutch, the default, for"
               " true_online)", choices=tuple(TRACES)),
        Option("alpha", "float", default_alpha, "the paper's α: step size summed over the tilings",
               lo=0.0),
        Option("alpha_per_weight", "float", None, "per-weight step size (wins over alpha)", lo=0.0),
        Option("gamma", "float", 0.93, "discount", lo=0.0, hi=1.0),
        Option("lambda", "float", 0.9, "trace decay", lo=0.0, hi=1.0),
        Option("epsilon", "float", 0.1, "ε-greedy exploration", lo=0.0, hi=1.0),
        Option("tilings", "int", 8, "number of tilings", lo=1, hi=256),
        Option("offsets", "choice", "random", "tile offsets", choices=tuple(OFFSETS)),
        Option("zmin", "float", 0.01, "traces below this are dropped", lo=0.0, hi=0.999),
        Option("bootstrap_on_truncation", "bool", True, "bootstrap at the time cap"),
        Option("decision_interval", "int", 1, "simulation steps per decision (SMDP)", lo=1),
        Option("learning", "bool", True, "false: greedy, no updates (evaluation)"),
        Option("learner", "text", None, "learner name in the run (default CLASS@ROBOT_ID)"),
        Option("load_weights", "text", None, ".npz weights to start from"),
        Option("save_weights", "text", None, ".npz written at the end of each trial"),
    )


def read_settings(options: dict[str, str], owner: str, default_alpha: float) -> LearnerSettings:
    """Parse and check the learner's options; a bad value is a TbsimError naming the key."""
    o = OptionReader(options, owner)
    algorithm = o.choice("algorithm", "sarsa", ALGORITHMS)
    if algorithm == "true_online":
        traces = o.choice("traces", "dutch", TRACES)
        if traces != "dutch":
            raise TbsimError(
                f"option traces={o.raw('traces')!r} ({owner}): true online Sarsa(λ) uses dutch "
                "traces only (leave traces unset or give traces=dutch)"
            )
    else:
        traces = o.choice("traces", "replacing", TRACES)
        if traces == "dutch":
            raise TbsimError(f"option traces=dutch ({owner}): dutch traces need algorithm=true_online")
        if algorithm == "peng" and traces == "replacing-clear":
            raise TbsimError(f"option traces=replacing_clear ({owner}): Peng's Q(λ) takes "
                             "accumulating, replacing or none")
    per_weight = o.float("alpha_per_weight", 0.0, lo=0.0) if o.has("alpha_per_weight") else None
    total = None if per_weight is not None else o.float("alpha", default_alpha, lo=0.0)
    return LearnerSettings(
        algorithm=algorithm,
        traces=traces,
        alpha_total=total,
        alpha_per_weight=per_weight,
        gamma=o.float("gamma", 0.93, lo=0.0, hi=1.0),
        lam=o.float("lambda", 0.9, lo=0.0, hi=1.0),
        epsilon=o.float("epsilon", 0.1, lo=0.0, hi=1.0),
        tilings=o.int("tilings", 8, lo=1, hi=256),
        offsets=o.choice("offsets", "random", OFFSETS),
        zmin=o.float("zmin", 0.01, lo=0.0, hi=0.999),
        bootstrap_on_truncation=o.bool("bootstrap_on_truncation", True),
        decision_interval=o.int("decision_interval", 1, lo=1),
        learning=o.bool("learning", True),
        learner=o.str("learner"),
        load_weights=o.path("load_weights"),
        save_weights=o.path("save_weights"),
    )
