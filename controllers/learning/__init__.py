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

from tbsim.controllers.learning.goalie import ScriptedGoalie
from tbsim.controllers.learning.interceptor import LearningInterceptor
from tbsim.controllers.learning.shooter import LearningShooter

__all__ = ["LearningInterceptor", "LearningShooter", "ScriptedGoalie"]
