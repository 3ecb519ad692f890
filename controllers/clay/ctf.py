"""Clay nodes of the capture-the-flag teams that the other domains do not use."""

from __future__ import annotations

import logging

from tbsim.controllers.clay.node import CachedVectorNode, VectorNode
from tbsim.geometry.units import HUGE

log = logging.getLogger("tbsim.controllers.clay")

__all__ = ["v_Avoid_v"]


class v_Avoid_v(CachedVectorNode):
    """Repulsion from one point: full (HUGE) within ``safety``, linear out to ``sphere``, else 0.

    The child's vector is rescaled in place by ``setr`` with the (never positive) magnitude, which
    turns it to point away, and becomes ``last``. Illegal parameters keep sphere 1, safety 0.
    """

    __slots__ = ("sphere", "safety", "hazard")

    def __init__(self, sphere: float, safety: float, hazard: VectorNode) -> None:
        super().__init__()
        self.hazard = hazard
        if sphere < safety or sphere < 0 or safety < 0:
            log.warning("v_Avoid_v: illegal parameters")
            sphere, safety = 1.0, 0.0
        self.sphere = sphere
        self.safety = safety

    def update(self, t: int) -> None:
        h = self.hazard.value(t)
        r = h.r
        if r < self.safety:
            m = -1 * HUGE
        elif r < self.sphere:
            m = (-1 * (self.sphere - r)) / (self.sphere - self.safety)
        else:
            m = 0.0
        h.setr(m)
        self.last = h
