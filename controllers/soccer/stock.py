"""The stock TeamBots SoccerBots teams, registered as a tbsim plugin under their .dsc names.

``robocup.dsc`` names them bare (``AIKHomoG``, ``SchemaDemo``, ...), as TeamBots found them on its
class path, so they are registered under exactly those names.
"""

from __future__ import annotations

from tbsim.plugins import LazyClasses, hookimpl

#: .dsc name → control-system class, in the spec's priority order (each module is imported when
#: its class is first looked up: registering them imports none, and only PermHomoG needs numpy).
STOCK_TEAMS = LazyClasses({
    "GoToBall": "tbsim.controllers.soccer.gotoball:GoToBall",
    "BasicTeam": "tbsim.controllers.soccer.basicteam:BasicTeam",
    "SchemaDemo": "tbsim.controllers.soccer.schemademo:SchemaDemo",
    "AIKHomoG": "tbsim.controllers.soccer.aikhomog:AIKHomoG",
    "Kechze": "tbsim.controllers.soccer.kechze:Kechze",
    "BrianTeam": "tbsim.controllers.soccer.brianteam:BrianTeam",
    "BriSpec": "tbsim.controllers.soccer.brispec:BriSpec",
    "JunTeamHeteroG": "tbsim.controllers.soccer.junteamheterog:JunTeamHeteroG",
    "CommTeam": "tbsim.controllers.soccer.commteam:CommTeam",
    "DTeam": "tbsim.controllers.soccer.dteam:DTeam",
    "MattiHetero": "tbsim.controllers.soccer.mattihetero:MattiHetero",
    "LoneForwardTeamHomoG": "tbsim.controllers.soccer.loneforwardteamhomog:LoneForwardTeamHomoG",
    "DaveHeteroG": "tbsim.controllers.soccer.daveheterog:DaveHeteroG",
    "DoogHeteroG": "tbsim.controllers.soccer.doogheterog:DoogHeteroG",
    "DoogHomoG": "tbsim.controllers.soccer.dooghomog:DoogHomoG",
    "CDTeamHetero": "tbsim.controllers.soccer.cdteamhetero:CDTeamHetero",
    "FemmeBotsHeteroG": "tbsim.controllers.soccer.femmebotsheterog:FemmeBotsHeteroG",
    "PermHomoG": "tbsim.controllers.soccer.permhomog:PermHomoG",
    "SchemaNewHetero": "tbsim.controllers.soccer.schemanewhetero:SchemaNewHetero",
    "SibHeteroG": "tbsim.controllers.soccer.sibheterog:SibHeteroG",
})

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
    for name in STOCK_TEAMS:
        register("control", name, STOCK_TEAMS.factory(name), aliases=STOCK_ALIASES.get(name, ()))
