"""Static circular obstacles: ``ObstacleSim`` and ``ObstacleInvisibleSim`` (spec §7.1).

An obstacle blocks robots and bounces balls. Its closest point from P is the vector from P towards
its centre with length max(0, dist − r); the soccer corners are four invisible ones.
"""

from __future__ import annotations

from tbsim.objects.base import CircularBody, SimulatedObject


class ObstacleSim(CircularBody, SimulatedObject):
    #: reads no dictionary / --set option (see tbsim.plugins.options)
    declared_options = ()
    is_obstacle = True
    java_name = "EDU.gatech.cc.is.simulation.ObstacleSim"

    def draw(self, canvas) -> None:  # type: ignore[no-untyped-def]
        canvas.circle(self.x, self.y, self.radius, self.fg, self.bg)


class ObstacleInvisibleSim(ObstacleSim):
    java_name = "EDU.gatech.cc.is.simulation.ObstacleInvisibleSim"

    def draw(self, canvas) -> None:  # type: ignore[no-untyped-def]
        pass
