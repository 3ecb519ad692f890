"""Plugin: registers ``HybridTeam`` (also ``tbsim.controllers.hybrid.HybridTeam``), lazily, so a
game that does not field it does not import numpy."""

from __future__ import annotations

from tbsim.plugins import hookimpl, lazy


@hookimpl
def tbsim_register(register):  # type: ignore[no-untyped-def]
    register("control", "HybridTeam", lazy("tbsim.controllers.hybrid.team:HybridTeam"),
             aliases=("tbsim.controllers.hybrid.HybridTeam",))
