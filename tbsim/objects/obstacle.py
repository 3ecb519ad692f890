"""Static circular obstacles: ``ObstacleSim`` and ``ObstacleInvisibleSim`` (spec §7.1).

An obstacle blocks robots and bounces balls. Its closest point from P is the vector from P towards
its centre with length max(0, dist − r); the soccer corners are four invisible ones.
"""

from __future__ import annotations

from math import sqrt

from tbsim.geometry.vec2 import Vec2
from tbsim.objects.base import SimulatedObject


class ObstacleSim(SimulatedObject):
    is_obstacle = True
    #: closest point is towards the centre with length max(0, dist − radius): physics loops inline it
    circular = True
    java_name = "EDU.gatech.cc.is.simulation.ObstacleSim"

    def closest_point(self, fx: float, fy: float) -> Vec2:
        v = Vec2(self.x, self.y)
        v.sub(Vec2(fx, fy))
        r = self.radius
        if v.r < r:
            v.setr(0.0)
        else:
            v.setr(v.r - r)
        return v

    def closest_dist(self, fx: float, fy: float) -> float:
        dx = self.x - fx
        dy = self.y - fy
        d = sqrt(dx * dx + dy * dy)
        r = self.radius
        return 0.0 if d < r else d - r

    def draw(self, canvas) -> None:  # type: ignore[no-untyped-def]
        canvas.circle(self.x, self.y, self.radius, self.fg, self.bg)


class ObstacleInvisibleSim(ObstacleSim):
    java_name = "EDU.gatech.cc.is.simulation.ObstacleInvisibleSim"

    def draw(self, canvas) -> None:  # type: ignore[no-untyped-def]
        pass
