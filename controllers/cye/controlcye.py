"""``ControlCye`` (``Domains/Cye``): drive slowly, turning a quarter turn left every 30 s.

At t = 0 it takes the current steer heading and speed 0.1; from then on, each time the clock
reaches the next multiple of 30 s, the heading grows by π/2 (less 2π past 2π). Every step it
commands that heading and speed.
"""

from __future__ import annotations

from tbsim.cye.control import ControlSystemCye
from tbsim.kernel.control import OK

PERIOD_MS = 30000
SPEED = 0.1
PI = 3.141592653589793


class ControlCye(ControlSystemCye):
    """Square-ish loops at a tenth of full speed."""

    #: reads no dictionary / --set option (see tbsim.plugins.options)
    declared_options = ()

    def configure(self) -> None:
        self.heading = 0.0
        self.speed = 0.0
        self.counter = 0

    def step(self) -> int:
        robot = self.robot
        now = robot.get_time()
        if now == 0:
            self.heading = robot.get_steer_heading(now)
            self.speed = SPEED
            self.counter = 1
        elif now >= self.counter * PERIOD_MS:
            self.heading = self.heading + PI / 2
            if self.heading > 2 * PI:
                self.heading -= 2 * PI
            self.speed = SPEED
            self.counter += 1
        robot.set_steer_heading(now, self.heading)
        robot.set_speed(now, self.speed)
        return OK
