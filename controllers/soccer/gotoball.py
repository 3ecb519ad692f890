"""GoToBall: every player runs straight at the ball at full speed and kicks when it can.

TeamBots' simplest stock team (stock-teams §4): no state, no roles, no side logic. The sensor
calls come in the original's order (time, ball, steer, speed, can-kick, kick), which matters only
for bit-exact traces: a kick turns the ball's −0.0 coordinates into +0.0 for later robots.
"""

from __future__ import annotations

from tbsim.kernel.control import OK, ControlSystem


class GoToBall(ControlSystem):
    """Steer at the ball, full speed, kick whenever the ball is in the kicker."""

    #: reads no dictionary / --set option (see tbsim.plugins.options)
    declared_options = ()

    robot_kind = "SocSmall"

    def step(self) -> int:
        robot = self.robot
        ts = robot.get_time()
        robot.set_steer_heading(ts, robot.get_ball(ts).t)
        robot.set_speed(ts, 1.0)
        if robot.can_kick(ts):
            robot.kick(ts)
        return OK
