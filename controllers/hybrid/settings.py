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
