"""The forage control systems, registered as a tbsim plugin.

TeamBots ran each domain from its own directory, whose classes formed the default package, so two
domains can both have a class ``forage`` (or ``SchemaDemo``). tbsim registers them qualified by
the domain directory (``Forage.forage``, ``ForageAAAI97.forage``; the Walls domain's
``Walls.SchemaDemo`` is in :mod:`tbsim.controllers.walls.stock`); the
loader resolves a bare name first in the scene file's directory's domain, and falls back to a
same-named domain class that fits the robot (see :mod:`tbsim.kernel.loader`). ``forage`` alone is
the Forage domain's team.
"""

from __future__ import annotations

from tbsim.plugins import hookimpl, lazy

#: registered name → (its control-system class, imported when first used; aliases)
FORAGE_TEAMS = {
    "Forage.forage": ("tbsim.controllers.forage.forage:Forage", ("forage",)),
    "ForageAAAI97.forage": ("tbsim.controllers.forage.aaai97:ForageAAAI97", ()),
}


@hookimpl
def tbsim_register(register):  # type: ignore[no-untyped-def]
    """Register the forage teams as ``control`` factories."""
    for name, (target, aliases) in FORAGE_TEAMS.items():
        register("control", name, lazy(target), aliases=aliases)
