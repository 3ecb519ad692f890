"""``SocFieldSmallSim``: the RoboCup small-size field drawing (spec §5.10). It has no physics.

The walls themselves are hard-coded in the robot and the ball (x = ±1.37, y = ±0.7625); this object
only draws the markings: the outer rectangle ±1.39 × ±0.7825, centre line, centre circle of radius
0.15, defence zones 0.225 deep and 1.0 wide, goal boxes 0.1 deep and 0.5 wide.
"""

from __future__ import annotations

from tbsim.geometry.vec2 import Vec2
from tbsim.objects.base import FAR, SimulatedObject

WHITE = 0xFFFFFF


class SocFieldSmallSim(SimulatedObject):
    java_name = "EDU.gatech.cc.is.simulation.SocFieldSmallSim"

    def closest_point(self, fx: float, fy: float) -> Vec2:
        return Vec2(FAR, 0.0)

    def closest_dist(self, fx: float, fy: float) -> float:
        return FAR

    def get_position(self) -> Vec2:
        return Vec2(FAR, 0.0)

    def draw(self, canvas) -> None:  # type: ignore[no-untyped-def]
        line = self.bg
        canvas.rect(-1.39, -0.7825, 1.39, 0.7825, self.fg, line)
        canvas.rect(-1.37, -0.7625, 1.37, 0.7625, None, WHITE)
        canvas.line(0.0, -0.7625, 0.0, 0.7625, WHITE)
        canvas.circle(0.0, 0.0, 0.15, None, WHITE)
        for sx in (-1.0, 1.0):
            # defence zone
            canvas.rect(sx * 1.37, -0.5, sx * (1.37 - 0.225), 0.5, None, WHITE)
            # goal box behind the line
            canvas.rect(sx * 1.37, -0.25, sx * (1.37 + 0.1), 0.25, None, WHITE)
