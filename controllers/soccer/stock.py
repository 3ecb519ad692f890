"""The stock TeamBots SoccerBots teams, registered as a tbsim plugin under their .dsc names.

``robocup.dsc`` names them bare (``AIKHomoG``, ``SchemaDemo``, ...), as TeamBots found them on its
class path, so they are registered under exactly those names.
"""

from __future__ import annotations

from tbsim.plugins import hookimpl

from tbsim.controllers.soccer.aikhomog import AIKHomoG
from tbsim.controllers.soccer.basicteam import BasicTeam
from tbsim.controllers.soccer.gotoball import GoToBall
from tbsim.controllers.soccer.kechze import Kechze
from tbsim.controllers.soccer.schemademo import SchemaDemo
from tbsim.controllers.soccer.cdteamhetero import CDTeamHetero
from tbsim.controllers.soccer.femmebotsheterog import FemmeBotsHeteroG
from tbsim.controllers.soccer.permhomog import PermHomoG
from tbsim.controllers.soccer.schemanewhetero import SchemaNewHetero
from tbsim.controllers.soccer.sibheterog import SibHeteroG

#: .dsc name → control-system class, in the spec's priority order.
STOCK_TEAMS = {
    "GoToBall": GoToBall,
    "BasicTeam": BasicTeam,
    "SchemaDemo": SchemaDemo,
    "AIKHomoG": AIKHomoG,
    "Kechze": Kechze,
    # issue 15, part 4
    "CDTeamHetero": CDTeamHetero,
    "FemmeBotsHeteroG": FemmeBotsHeteroG,
    "PermHomoG": PermHomoG,
    "SchemaNewHetero": SchemaNewHetero,
    "SibHeteroG": SibHeteroG,
}


@hookimpl
def tbsim_register(register):  # type: ignore[no-untyped-def]
    """Register every stock team as a ``control`` factory."""
    for name, cls in STOCK_TEAMS.items():
        register("control", name, cls)
