"""BriSpec: Brian McNamara's heterogeneous variant of BrianTeam (TeamBots 2.0e ``BriSpec``).

Player 0 keeps goal: it always runs at full speed toward a spot 6 cm out from our goal on the line
to the ball (the spot's y held between the goal posts), kicking whenever it can. Player 1 is a
forward that stays up the field: in its own half it runs for the centre spot (kicking if the ball
is in its kicker), beyond x = ±0.1 into the other half it plays BrianTeam. Everyone else plays
BrianTeam.

It shares BrianTeam's Java statics (``shared_state("BrianTeam")``). The goalie's
"Goalie clear the ball!" message goes to logging. TeamBots' stock ``commdemo.dsc`` names this
class ``JavaSoccer.teams.BriSpec``; it is registered under that name too.

Deterministic: no random numbers, no clock. tbsim replays Java's games goal for goal in exact
mode (``tests/teams/test_teams1_reference_games.py``).
"""

from __future__ import annotations

import logging

from tbsim.geometry.vec2 import Vec2
from tbsim.kernel.control import OK

from tbsim.controllers.soccer.brianteam import BrianTeam, sett_heading, toward

log = logging.getLogger("tbsim.controllers.soccer.brispec")

#: Player 1 plays BrianTeam once it is this far (m) into the opponents' half.
FORWARD_LINE = 0.1


class BriSpec(BrianTeam):
    """TeamBots' BriSpec: a goalie, a forward held up the field, and three BrianTeam players."""

    def step(self) -> int:
        self.set_instance_vars()
        robot = self.robot
        ts = self.curr_time
        player = robot.get_player_number(ts)
        if player == 0:
            heading = sett_heading(self.defend_goal())
            robot.set_steer_heading(ts, heading)
            robot.set_speed(ts, 1.0)
            if robot.can_kick(ts):
                log.info("--> Goalie clear the ball!")
                robot.kick(ts)
        elif player == 1:
            me = self.me
            if (self.i_am_on_west_team() and me.x > -FORWARD_LINE) or (
                self.i_am_on_east_team() and me.x < FORWARD_LINE
            ):
                self.brian_step()
            else:
                self.act(toward(me, Vec2(0, 0)).t, True)
        else:
            self.brian_step()
        return OK
