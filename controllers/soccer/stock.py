"""The stock TeamBots SoccerBots teams, registered as a tbsim plugin under their .dsc names.

``robocup.dsc`` names them bare (``AIKHomoG``, ``SchemaDemo``, ...), as TeamBots found them on its
class path, so they are registered under exactly those names.
"""

from __future__ import annotations

from tbsim.plugins import hookimpl

from tbsim.controllers.soccer.aikhomog import AIKHomoG
from tbsim.controllers.soccer.basicteam import BasicTeam
from tbsim.controllers.soccer.brianteam import BrianTeam
from tbsim.controllers.soccer.brispec import BriSpec
from tbsim.controllers.soccer.cdteamhetero import CDTeamHetero
from tbsim.controllers.soccer.commteam import CommTeam
from tbsim.controllers.soccer.daveheterog import DaveHeteroG
from tbsim.controllers.soccer.doogheterog import DoogHeteroG
from tbsim.controllers.soccer.dooghomog import DoogHomoG
from tbsim.controllers.soccer.dteam import DTeam
from tbsim.controllers.soccer.femmebotsheterog import FemmeBotsHeteroG
from tbsim.controllers.soccer.gotoball import GoToBall
from tbsim.controllers.soccer.junteamheterog import JunTeamHeteroG
from tbsim.controllers.soccer.kechze import Kechze
from tbsim.controllers.soccer.loneforwardteamhomog import LoneForwardTeamHomoG
from tbsim.controllers.soccer.mattihetero import MattiHetero
from tbsim.controllers.soccer.permhomog import PermHomoG
from tbsim.controllers.soccer.schemademo import SchemaDemo
from tbsim.controllers.soccer.schemanewhetero import SchemaNewHetero
from tbsim.controllers.soccer.sibheterog import SibHeteroG

#: .dsc name → control-system class, in the spec's priority order.
STOCK_TEAMS = {
    "GoToBall": GoToBall,
    "BasicTeam": BasicTeam,
    "SchemaDemo": SchemaDemo,
    "AIKHomoG": AIKHomoG,
    "Kechze": Kechze,
    "BrianTeam": BrianTeam,
    "BriSpec": BriSpec,
    "JunTeamHeteroG": JunTeamHeteroG,
    "CommTeam": CommTeam,
    "DTeam": DTeam,
    "MattiHetero": MattiHetero,
    "LoneForwardTeamHomoG": LoneForwardTeamHomoG,
    "DaveHeteroG": DaveHeteroG,
    "DoogHeteroG": DoogHeteroG,
    "DoogHomoG": DoogHomoG,
    "CDTeamHetero": CDTeamHetero,
    "FemmeBotsHeteroG": FemmeBotsHeteroG,
    "PermHomoG": PermHomoG,
    "SchemaNewHetero": SchemaNewHetero,
    "SibHeteroG": SibHeteroG,
}

#: Other names a stock scene uses for a team: TeamBots' own commdemo.dsc names its two teams
#: with a package the distribution's (package-less) classes do not have. An alias only applies
#: once its team is in STOCK_TEAMS.
STOCK_ALIASES = {
    "BriSpec": ("JavaSoccer.teams.BriSpec",),
    "CommTeam": ("JavaSoccer.teams.CommTeam",),
}


@hookimpl
def tbsim_register(register):  # type: ignore[no-untyped-def]
    """Register every stock team as a ``control`` factory."""
    for name, cls in STOCK_TEAMS.items():
        register("control", name, cls, aliases=STOCK_ALIASES.get(name, ()))
