"""DoogHeteroG: DoogHomoG with a goalie-crasher and more patience when stuck.

The same attacker / goalie / goon roles as :mod:`dooghomog` (whose docstring has the details and
the randomness note), with two differences: player 4 is "Tocchet", who always runs at the
opponent that (by the original's mixed-up test) is nearest their goal, and a robot waits 100
motionless steps, not 50, before its random escape heading.

Tocchet's test compares an *egocentric* opponent vector with the *absolute* goal, and the
teammates' surface points shifted by that vector (quirk kept). With no such opponent the heading
is 0 (the ``Vec2(99999, 0)`` it starts from).
"""

from __future__ import annotations

from tbsim.geometry.vec2 import Vec2

from tbsim.controllers.soccer.dooghomog import DoogHomoG


class DoogHeteroG(DoogHomoG):
    """TeamBots' DoogHeteroG."""

    team_name = "DoogHeteroG"
    stuck_limit = 100.0

    def choose_heading(self) -> float:
        if self.robot.get_player_number(-1) == 4:
            return self._tocchet()
        return super().choose_heading()

    def _tocchet(self) -> float:
        goalie = Vec2(99999.0, 0.0)
        theirs = self.their_goal
        gx = theirs.x + self.mx
        gy = theirs.y + self.my
        for o in self.opps:
            if self._closest_to(o.x, o.y, gx, gy):
                goalie.setx(o.x)
                goalie.sety(o.y)
        return goalie.t
