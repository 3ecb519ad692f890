"""``SocFieldSmallSim``: the RoboCup small-size field drawing (spec §5.10). It has no physics.

The walls are where the robot and the ball bounce (x = ±1.37, y = ±0.7625, the constants below, the
one definition both use); this object only draws the markings: the outer rectangle ±1.39 × ±0.7825, centre line, centre circle of radius
0.15, defence zones 0.225 deep and 1.0 wide, corner marks, goals 0.1 deep and 0.5 wide. Like
TeamBots it does not fill the field: the scene's background shows through.
"""

from __future__ import annotations

from tbsim.geometry.vec2 import Vec2
from tbsim.objects.base import FAR, SimulatedObject

#: the walls robots and the ball bounce off (m), and the goal mouth's half width
FIELD_X = 1.37
FIELD_Y = 0.7625
GOAL_X = FIELD_X
GOAL_HALF_WIDTH = 0.25

WHITE = 0xFFFFFF
GOAL_BLUE = 0x0000FF


class SocFieldSmallSim(SimulatedObject):
    #: reads no dictionary / --set option (see tbsim.plugins.options)
    declared_options = ()
    java_name = "EDU.gatech.cc.is.simulation.SocFieldSmallSim"

    def closest_point(self, fx: float, fy: float) -> Vec2:
        return Vec2(FAR, 0.0)

    def closest_dist(self, fx: float, fy: float) -> float:
        return FAR

    def get_position(self) -> Vec2:
        return Vec2(FAR, 0.0)

    def draw(self, canvas) -> None:  # type: ignore[no-untyped-def]
        """White markings as TeamBots drew them, with its pixel thicknesses (the outer line 4 px,
        the rest 2 px, each thickness drawn inwards), and the two goals filled blue outside it."""
        px = canvas.scale
        for k in range(4):  # outer boundary ±1.39 × ±0.7825
            d = k * px
            canvas.rect(-1.39 + d, -0.7825 + d, 1.39 - d, 0.7825 - d, None, WHITE)
        canvas.line(0.0, -0.7825, 0.0, 0.7825, WHITE, 2.0)  # centre line
        canvas.circle(0.0, 0.0, 0.15, None, WHITE)  # centre circle
        canvas.circle(0.0, 0.0, 0.15 + px, None, WHITE)
        for sx in (-1.0, 1.0):
            for k in range(2):  # defence zone: 0.225 deep from the outer line, 1.0 wide
                d = k * px
                canvas.rect(sx * (1.39 - d), -0.5 + d, sx * (1.39 - 0.225 + d), 0.5 - d, None, WHITE)
            for sy in (-1.0, 1.0):  # corner marks cutting the four corners
                for k in range(2):
                    d = k * px
                    canvas.line(sx * 1.37, sy * (0.7325 - d), sx * (1.34 - d), sy * 0.7625, WHITE, 1.0)
            # goal: 0.1 deep and 0.5 wide, against the inner edge of the outer line
            inner = 1.39 - 4 * px
            canvas.rect(sx * inner, -0.25, sx * (inner + 0.1), 0.25, GOAL_BLUE, None)
