"""The Cye domains' control systems, registered as a tbsim plugin.

TeamBots ran each domain from its own directory, so these are registered qualified by it
(``Cye.ControlCye``, ``CyeSoccer.GoToBall``); the loader resolves a bare name in a scene of that
directory first, and otherwise falls back to the same-named domain class that fits the robot, so
``GoToBall`` on a Cye is this one and the SoccerBots ``GoToBall`` keeps its name.
"""

from __future__ import annotations

from tbsim.plugins import hookimpl, lazy

CYE_TEAMS = {
    "Cye.ControlCye": ("tbsim.controllers.cye.controlcye:ControlCye", ("ControlCye",)),
    "CyeSoccer.GoToBall": ("tbsim.controllers.cye.gotoball:GoToBall", ()),
}


@hookimpl
def tbsim_register(register):  # type: ignore[no-untyped-def]
    """Register the Cye control systems as ``control`` factories."""
    for name, (target, aliases) in CYE_TEAMS.items():
        register("control", name, lazy(target), aliases=aliases)
