"""Plugin: registers the learning controllers and the episode referees under their .dsc names.

Control systems: ``LearningShooter``, ``LearningInterceptor``, ``ScriptedGoalie`` (also under
``tbsim.controllers.learning.*``). Objects: ``tbsim.scenarios.ShootingReferee`` and
``tbsim.scenarios.InterceptionReferee`` (also bare).

Registration is lazy (:class:`tbsim.plugins.lazy`): these classes need numpy, which a soccer game
that does not use them should not pay for at start-up. The referees' report (episodes, outcomes,
mean return) is summarised for ``tbsim run`` here too.
"""

from __future__ import annotations

from tbsim.plugins import hookimpl, lazy

CONTROL_SYSTEMS = {
    "LearningShooter": "tbsim.controllers.learning.shooter:LearningShooter",
    "LearningInterceptor": "tbsim.controllers.learning.interceptor:LearningInterceptor",
    "ScriptedGoalie": "tbsim.controllers.learning.goalie:ScriptedGoalie",
}

REFEREES = {
    "tbsim.scenarios.ShootingReferee": "tbsim.scenarios.shooting:ShootingReferee",
    "tbsim.scenarios.InterceptionReferee": "tbsim.scenarios.interception:InterceptionReferee",
}


@hookimpl
def tbsim_register(register):  # type: ignore[no-untyped-def]
    for name, target in CONTROL_SYSTEMS.items():
        register("control", name, lazy(target), aliases=(f"tbsim.controllers.learning.{name}",))
    for name, target in REFEREES.items():
        register("object", name, lazy(target), aliases=(name.rsplit(".", 1)[-1],))


@hookimpl
def tbsim_report_lines(report):  # type: ignore[no-untyped-def]
    """The episodes a learning scenario played, by outcome, and their mean return."""
    if "scenario" not in report:
        return None
    outcomes = ", ".join(f"{n} {o}" for o, n in sorted((report.get("outcomes") or {}).items()))
    mean = report.get("mean_return")
    return [f"{report['scenario']}: {report.get('episodes', 0)} episodes ({outcomes or 'none ended'})"
            + (f", mean return {mean:.3f}" if mean is not None else "")]
