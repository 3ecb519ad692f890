"""The hybrid team's options: every choice Fig. 4(b) leaves open, with its default.

Options come from the scene's ``dictionary`` and ``--set``; all keys start with ``hybrid_``. A key
``hybrid_west_X`` or ``hybrid_east_X`` overrides ``hybrid_X`` for that side only, so one game can
field two differently configured hybrid teams.

==========================  ==========  ===================================================
key (after ``hybrid_``)     default     meaning
==========================  ==========  ===================================================
skills                      learned     learned | scripted: the shooter and interceptor
                                        roles use the learned skills or their scripted
                                        fallbacks (kick at the goal centre; chase the ball)
learned_shooter             true        with skills=learned: false plays the scripted kick
learned_interceptor         true        with skills=learned: false plays the scripted chase
                                        (the two switch one skill off, for ablations)
shooter_weights             packaged    .npz from ``tbsim learn descriptions/shooting.dsc``
interceptor_weights         packaged    .npz from ``tbsim learn descriptions/interception.dsc``
unseen                      scripted    scripted | greedy: in a state the skill never
                                        visited in training (all action values equal) use
                                        the scripted action, or the first greedy one
goalie                      fixed       fixed (player 0 keeps goal) | nearest (the robot
                                        nearest our goal, re-chosen every step)
shoot_range                 1.0         m, ball → attacked goal: the ball player shoots
                                        (learned skill) inside it, dribbles outside
intercept_speed             0.05        m/s: a ball faster than this is intercepted ...
intercept_near              0.20        m: ... unless the ball player is nearer than this
defenders                   2           field players kept between ball and our goal
                                        (the rest support the attack); role_policy=sarsa
                                        chooses it instead
role_policy                 rules       rules | sarsa (cooperative learning, see
                                        :mod:`.role_learner`)
==========================  ==========  ===================================================

The cooperative learner's own keys (``role_*``) are listed in :mod:`.role_learner`.
"""

from __future__ import annotations

import os
from dataclasses import dataclass
from typing import Any

from tbsim.scenarios.options import OptionReader

__all__ = ["HybridSettings", "PACKAGED_WEIGHTS", "read_hybrid_settings", "side_options"]

_HERE = os.path.dirname(os.path.abspath(__file__))
#: skill → the packaged default weights (see weights/README.md for the commands)
PACKAGED_WEIGHTS = {
    "shooter": os.path.join(_HERE, "weights", "shooter.npz"),
    "interceptor": os.path.join(_HERE, "weights", "interceptor.npz"),
}


@dataclass(frozen=True)
class HybridSettings:
    skills: str
    learned_shooter: bool
    learned_interceptor: bool
    shooter_weights: str
    interceptor_weights: str
    unseen: str
    goalie: str
    shoot_range: float
    intercept_speed: float
    intercept_near: float
    defenders: int
    role_policy: str


def side_options(options: dict[str, str], east: bool) -> dict[str, str]:
    """The ``hybrid_*`` options seen by one side, ``hybrid_<side>_X`` overriding ``hybrid_X``
    (returned as ``hybrid_X``; other keys are dropped)."""
    mine = "hybrid_east_" if east else "hybrid_west_"
    other = "hybrid_west_" if east else "hybrid_east_"
    out: dict[str, str] = {}
    for k, v in options.items():
        if k.startswith("hybrid_") and not k.startswith(mine) and not k.startswith(other):
            out[k] = v
    for k, v in options.items():
        if k.startswith(mine):
            out["hybrid_" + k[len(mine):]] = v
    return out


def read_hybrid_settings(options: dict[str, Any], east: bool) -> HybridSettings:
    """Parse one side's options; a bad value is a TbsimError naming the key."""
    o = OptionReader(side_options(options, east), "HybridTeam")
    return HybridSettings(
        skills=o.choice("hybrid_skills", "learned", {"learned": "learned", "scripted": "scripted"}),
        learned_shooter=o.bool("hybrid_learned_shooter", True),
        learned_interceptor=o.bool("hybrid_learned_interceptor", True),
        shooter_weights=o.str("hybrid_shooter_weights") or PACKAGED_WEIGHTS["shooter"],
        interceptor_weights=o.str("hybrid_interceptor_weights") or PACKAGED_WEIGHTS["interceptor"],
        unseen=o.choice("hybrid_unseen", "scripted", {"scripted": "scripted", "greedy": "greedy"}),
        goalie=o.choice("hybrid_goalie", "fixed", {"fixed": "fixed", "nearest": "nearest"}),
        shoot_range=o.float("hybrid_shoot_range", 1.0, lo=0.0),
        intercept_speed=o.float("hybrid_intercept_speed", 0.05, lo=0.0),
        intercept_near=o.float("hybrid_intercept_near", 0.20, lo=0.0),
        defenders=o.int("hybrid_defenders", 2, lo=0, hi=4),
        role_policy=o.choice("hybrid_role_policy", "rules", {"rules": "rules", "sarsa": "sarsa"}),
    )


def _base_options() -> tuple[Any, ...]:
    from tbsim.plugins.options import Option

    return (
        Option("skills", "choice", "learned", "learned skills or their scripted fallbacks",
               choices=("learned", "scripted")),
        Option("learned_shooter", "bool", True, "with skills=learned: false plays the scripted kick"),
        Option("learned_interceptor", "bool", True,
               "with skills=learned: false plays the scripted chase"),
        Option("shooter_weights", "text", None, "shooting learner .npz (default: packaged)"),
        Option("interceptor_weights", "text", None, "interception learner .npz (default: packaged)"),
        Option("unseen", "choice", "scripted", "action in a state training never visited",
               choices=("scripted", "greedy")),
        Option("goalie", "choice", "fixed", "player 0 keeps goal, or the robot nearest it",
               choices=("fixed", "nearest")),
        Option("shoot_range", "float", 1.0, "ball → goal distance under which it shoots (m)",
               lo=0.0),
        Option("intercept_speed", "float", 0.05, "ball speed above which it intercepts (m/s)",
               lo=0.0),
        Option("intercept_near", "float", 0.20, "... unless the ball is nearer than this (m)",
               lo=0.0),
        Option("defenders", "int", 2, "field players kept in defence", lo=0, hi=4),
        Option("role_policy", "choice", "rules", "rules, or the cooperative Sarsa(λ) learner",
               choices=("rules", "sarsa")),
        Option("role_interval", "int", 20, "steps per role-policy decision", lo=1),
        Option("role_alpha", "float", 0.1, "role learner α (summed over tilings)", lo=0.0),
        Option("role_gamma", "float", 0.95, "role learner γ per decision", lo=0.0, hi=1.0),
        Option("role_lambda", "float", 0.9, "role learner λ", lo=0.0, hi=1.0),
        Option("role_epsilon", "float", 0.1, "role learner ε", lo=0.0, hi=1.0),
        Option("role_tilings", "int", 8, "role learner tilings", lo=1, hi=64),
        Option("role_learning", "bool", True, "false: greedy, no updates"),
        Option("role_load", "text", None, "role learner .npz to start from"),
        Option("role_save", "text", None, "role learner .npz written at each trial's end"),
    )


def declared_hybrid_options() -> tuple[Any, ...]:
    """Every key HybridTeam reads: ``hybrid_X`` and its one-side forms ``hybrid_west_X`` /
    ``hybrid_east_X``."""
    import dataclasses

    out = []
    for prefix, note in (("hybrid_", ""), ("hybrid_west_", " (West only)"),
                         ("hybrid_east_", " (East only)")):
        for o in _base_options():
            out.append(dataclasses.replace(o, name=prefix + o.name, help=o.help + note))
    return tuple(out)
