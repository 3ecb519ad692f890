"""The stock TeamBots SoccerBots teams, registered as a tbsim plugin under their .dsc names.

``robocup.dsc`` names them bare (``AIKHomoG``, ``SchemaDemo``, ...), as TeamBots found them on its
class path, so they are registered under exactly those names.
"""

from __future__ import annotations

from tbsim.plugins import hookimpl

from tbsim.controllers.soccer.aikhomog import AIKHomoG
from tbsim.controllers.soccer.basicteam import BasicTeam
from tbsim.controllers.soccer.daveheterog import DaveHeteroG
from tbsim.controllers.soccer.doogheterog import DoogHeteroG
from tbsim.controllers.soccer.dooghomog import DoogHomoG
from tbsim.controllers.soccer.gotoball import GoToBall
from tbsim.controllers.soccer.kechze import Kechze
from tbsim.controllers.soccer.schemademo import SchemaDemo

#: .dsc name → control-system class, in the spec's priority order.
STOCK_TEAMS = {
    "GoToBall": GoToBall,
    "BasicTeam": BasicTeam,
    "SchemaDemo": SchemaDemo,
    "AIKHomoG": AIKHomoG,
    "Kechze": Kechze,
    "DaveHeteroG": DaveHeteroG,
    "DoogHeteroG": DoogHeteroG,
    "DoogHomoG": DoogHomoG,
}


@hookimpl
def tbsim_register(register):  # type: ignore[no-untyped-def]
    """Register every stock team as a ``control`` factory."""
    for name, cls in STOCK_TEAMS.items():
        register("control", name, cls)
