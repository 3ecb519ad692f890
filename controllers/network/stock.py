"""The Network control systems, registered as a tbsim plugin (``Network.DumbNodeGen``, alias
``DumbNodeGen``; ``Network.DumbNode``, alias ``DumbNode``), like the forage teams."""

from __future__ import annotations

from tbsim.plugins import hookimpl, lazy

NETWORK_TEAMS = {
    "Network.DumbNodeGen": ("tbsim.controllers.network.dumbnode:DumbNodeGen", ("DumbNodeGen",)),
    "Network.DumbNode": ("tbsim.controllers.network.dumbnode:DumbNode", ("DumbNode",)),
}


@hookimpl
def tbsim_register(register):  # type: ignore[no-untyped-def]
    """Register the network nodes as ``control`` factories."""
    for name, (target, aliases) in NETWORK_TEAMS.items():
        register("control", name, lazy(target), aliases=aliases)
