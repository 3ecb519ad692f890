"""The Roads domain's control systems, registered as a tbsim plugin (``Roads.<name>``, with the
bare names as aliases: no other domain has classes of these names)."""

from __future__ import annotations

from tbsim.plugins import hookimpl, lazy

ROADS_TEAMS = {
    "Roads.goeast": ("tbsim.controllers.roads.goeast:GoEast", ("goeast",)),
    "Roads.gorescue": ("tbsim.controllers.roads.gorescue:GoRescue", ("gorescue",)),
    "Roads.gorescue2": ("tbsim.controllers.roads.gorescue:GoRescue2", ("gorescue2",)),
}


@hookimpl
def tbsim_register(register):  # type: ignore[no-untyped-def]
    """Register the Roads control systems as ``control`` factories."""
    for name, (target, aliases) in ROADS_TEAMS.items():
        register("control", name, lazy(target), aliases=aliases)
