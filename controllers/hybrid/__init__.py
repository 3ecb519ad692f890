"""The hybrid agent team of Leng & Lim (2011), Fig. 4(b): learned skills playing full games.

Our reading of Fig. 4(b) ("Agent Team Architecture") and §4: each robot *senses* the ball, its
teammates and its opponents through its own sensors; the sensed state goes to a *team-level
deliberation*; the deliberation's outcome — one decision per step for the whole side — is the
*action sent back to each player*, here a role from a minimal set of behaviours ("run to the
ball, stop the ball from crossing the line, etc."), and each role runs a behaviour, a learned
skill where the paper learned one (shooting, interception) and a scripted one otherwise. The
figure does not say how the deliberation decides, which roles exist, how often it decides, or
how sensed state reaches it; those choices are ours and every one is an option
(:mod:`.settings`):

* deliberation: a role table per step on a board in the run's context (:mod:`.board`), fed by
  each robot's sensor reports (no world objects are read, no module globals are kept);
* roles: goalie, interceptor, shooter, dribbler, defender, support;
* learned skills: the drills' agents and adapters (:mod:`.skills`), weights from ``tbsim learn``
  (packaged defaults in ``weights/``, see its README) played greedily;
* cooperative learning (beyond the paper, which leaves it as future work): ``role_policy=sarsa``
  learns how many defenders to keep with a shared Sarsa(λ) learner across matches
  (:mod:`.role_learner`).

The .dsc name is ``HybridTeam`` (registered by :mod:`.plugin`).
"""

from __future__ import annotations

import importlib
from typing import Any

__all__ = ["HybridTeam"]


def __getattr__(name: str) -> Any:
    # Imported on first use, so that registering the plugin does not import numpy.
    if name == "HybridTeam":
        return importlib.import_module("tbsim.controllers.hybrid.team").HybridTeam
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
