"""The Network control systems, registered as a tbsim plugin (``Network.DumbNodeGen``, alias
``DumbNodeGen``; ``Network.DumbNode``, alias ``DumbNode``), like the forage teams."""

from __future__ import annotations

from tbsim.controllers.network.dumbnode import DumbNode, DumbNodeGen
from tbsim.plugins import hookimpl

NETWORK_TEAMS = {
    "Network.DumbNodeGen": (DumbNodeGen, ("DumbNodeGen",)),
    "Network.DumbNode": (DumbNode, ("DumbNode",)),
}


@hookimpl
def tbsim_register(register):  # type: ignore[no-untyped-def]
    """Register the network nodes as ``control`` factories."""
    for name, (cls, aliases) in NETWORK_TEAMS.items():
        register("control", name, cls, aliases=aliases)
