"""The plugin module the ``tbsim.plugins`` entry point names: registers the team's players."""

from tbsim.plugins import hookimpl
from tbsim_example_team.players import Goalie, Striker


@hookimpl
def tbsim_register(register):
    register("control", "tbsim_example_team.Striker", Striker)
    register("control", "tbsim_example_team.Goalie", Goalie)
