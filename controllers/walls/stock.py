"""The Walls domain's SchemaDemo, registered as a tbsim plugin under ``Walls.SchemaDemo``.

The bare name ``SchemaDemo`` stays the SoccerBots team's; the loader picks this class for a scene
in a ``Walls`` directory, or for an N150 robot (see :mod:`tbsim.kernel.loader`).
"""

from __future__ import annotations

from tbsim.plugins import hookimpl, lazy


@hookimpl
def tbsim_register(register):  # type: ignore[no-untyped-def]
    """Register the Walls SchemaDemo as a ``control`` factory."""
    register("control", "Walls.SchemaDemo", lazy("tbsim.controllers.walls.schemademo:SchemaDemo"))
