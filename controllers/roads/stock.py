"""The Roads domain's control systems, registered as a tbsim plugin (``Roads.<name>``, with the
bare names as aliases: no other domain has classes of these names)."""

from __future__ import annotations

from tbsim.controllers.roads.goeast import GoEast
from tbsim.controllers.roads.gorescue import GoRescue, GoRescue2
from tbsim.plugins import hookimpl

ROADS_TEAMS = {
    "Roads.goeast": (GoEast, ("goeast",)),
    "Roads.gorescue": (GoRescue, ("gorescue",)),
    "Roads.gorescue2": (GoRescue2, ("gorescue2",)),
}


@hookimpl
def tbsim_register(register):  # type: ignore[no-untyped-def]
    """Register the Roads control systems as ``control`` factories."""
    for name, (cls, aliases) in ROADS_TEAMS.items():
        register("control", name, cls, aliases=aliases)
