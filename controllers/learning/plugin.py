"""Plugin: registers the learning controllers and the episode referees under their .dsc names.

Control systems: ``LearningShooter``, ``LearningInterceptor``, ``ScriptedGoalie`` (also under
``tbsim.controllers.learning.*``). Objects: ``tbsim.scenarios.ShootingReferee`` and
``tbsim.scenarios.InterceptionReferee`` (also bare).
"""

from __future__ import annotations

from tbsim.plugins import hookimpl
from tbsim.scenarios import REFEREES

from tbsim.controllers.learning.goalie import ScriptedGoalie
from tbsim.controllers.learning.interceptor import LearningInterceptor
from tbsim.controllers.learning.shooter import LearningShooter

CONTROL_SYSTEMS = {
    "LearningShooter": LearningShooter,
    "LearningInterceptor": LearningInterceptor,
    "ScriptedGoalie": ScriptedGoalie,
}


@hookimpl
def tbsim_register(register):  # type: ignore[no-untyped-def]
    for name, cls in CONTROL_SYSTEMS.items():
        register("control", name, cls, aliases=(f"tbsim.controllers.learning.{name}",))
    for cls in REFEREES:
        register("object", cls.java_name, cls, aliases=(cls.java_name.rsplit(".", 1)[-1],))
