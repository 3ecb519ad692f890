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
from tbsim.controllers.soccer.commteam import CommTeam
from tbsim.controllers.soccer.dteam import DTeam
from tbsim.controllers.soccer.gotoball import GoToBall
from tbsim.controllers.soccer.junteamheterog import JunTeamHeteroG
from tbsim.controllers.soccer.kechze import Kechze
from tbsim.controllers.soccer.loneforwardteamhomog import LoneForwardTeamHomoG
from tbsim.controllers.soccer.mattihetero import MattiHetero
from tbsim.controllers.soccer.schemademo import SchemaDemo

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
