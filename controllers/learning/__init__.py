"""Learning soccer controllers of Leng & Lim (2011), on :mod:`tbsim.learning`.

* :class:`LearningShooter` — kick direction past a goalie (19 actions);
* :class:`LearningInterceptor` — steering heading to intercept a kicked ball (11 actions);
* :class:`ScriptedGoalie` — the shooting scenario's goalie (tracking or patrol);
* :mod:`.adapters` — SocSmall sensors → the paper's 4 state variables, action sets;
* :mod:`.settings` — algorithm, traces, α, γ, λ, ε, tile coding from the ``options``;
* :mod:`.store` — the process's learners (weights persist across episodes and trials).

They run inside the episodes of a referee from :mod:`tbsim.scenarios` (see
``descriptions/shooting.dsc`` and ``descriptions/interception.dsc``).
"""

from __future__ import annotations

import importlib
from typing import Any

__all__ = ["LearningInterceptor", "LearningShooter", "ScriptedGoalie"]

_WHERE = {
    "LearningInterceptor": "tbsim.controllers.learning.interceptor",
    "LearningShooter": "tbsim.controllers.learning.shooter",
    "ScriptedGoalie": "tbsim.controllers.learning.goalie",
}


def __getattr__(name: str) -> Any:
    # Imported on first use, so that registering the plugin does not import numpy.
    if name in _WHERE:
        return getattr(importlib.import_module(_WHERE[name]), name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
