"""Ground strips: ``TerrainSim`` and the Roads domain's ``RoadSim``, ``HighwaySim``,
``SlowTerrainSim``, ``ImpassableTerrainSim`` (forage spec §2.9).

A ``linearobject`` strip with the wall's line geometry (same m = 1 quirk), but **not an
obstacle**, not pushable, not pickupable. Its closest point is the nearest centre-line point
shortened by the half-width (length 0 on the strip); its centre (what vision sees) is the
midpoint. An N150 robot whose tentative position lies on a strip drives at speed ×
``traversability`` in its next step: 1.0, 1.5 (road), 2.0 (highway), 0.5 (slow), 0.0
(impassable: a robot that gets on it never moves again).
"""

from __future__ import annotations

from tbsim.objects.base import SimulatedObject
from tbsim.objects.linear import LinearObstacleSim


class TerrainSim(LinearObstacleSim):
    is_obstacle = False
    is_terrain = True
    traversability = 1.0
    java_name = "EDU.cmu.cs.coral.simulation.TerrainSim"
    #: every terrain class prints the warning as "RoadSim: ..." in the original
    _warn_name = "RoadSim"

    #: vision sees the midpoint (the object's x, y), by the centre rule
    get_center = SimulatedObject.get_center
    center_dist = SimulatedObject.center_dist

    def draw(self, canvas) -> None:  # type: ignore[no-untyped-def]
        canvas.polygon(self.outline(), self.fg, None)
        for x, y in ((self.sx, self.sy), (self.ex, self.ey)):
            canvas.circle(x, y, self.radius, self.fg, self.bg)


class RoadSim(TerrainSim):
    traversability = 1.5
    java_name = "EDU.cmu.cs.coral.simulation.RoadSim"


class HighwaySim(TerrainSim):
    traversability = 2.0
    java_name = "EDU.cmu.cs.coral.simulation.HighwaySim"


class SlowTerrainSim(TerrainSim):
    traversability = 0.5
    java_name = "EDU.cmu.cs.coral.simulation.SlowTerrainSim"


class ImpassableTerrainSim(TerrainSim):
    traversability = 0.0
    java_name = "EDU.cmu.cs.coral.simulation.ImpassableTerrainSim"
