"""``BinSim``: a deposit bin, a visible marker on the floor (forage spec §2.4).

An ``AttractorSim`` that is neither pushable nor pickupable, and not an obstacle either: robots
drive over it. Vision sees it in its class and ``get_object_in_gripper`` reports it when its
centre is within 0.06 m of the gripper point. Dropping something on it does nothing: delivery is
the control system's business. Drawn as three nested square outlines of half-side ``radius``.
"""

from __future__ import annotations

from tbsim.objects.base import CentreBody
from tbsim.objects.attractor import AttractorSim


class BinSim(CentreBody, AttractorSim):
    is_pushable = False
    is_pickupable = False
    java_name = "EDU.gatech.cc.is.simulation.BinSim"

    def bind(self, world) -> None:  # type: ignore[no-untyped-def]
        """Bins take no part in the forage ledger (they are never held)."""


    def draw(self, canvas) -> None:  # type: ignore[no-untyped-def]
        self.draw_at(canvas, self.x, self.y)

    def draw_at(self, canvas, x: float, y: float) -> None:  # type: ignore[no-untyped-def]
        r = self.radius
        for k in (1.0, 2.0 / 3.0, 1.0 / 3.0):
            h = r * k
            canvas.rect(x - h, y - h, x + h, y + h, None, self.fg)
