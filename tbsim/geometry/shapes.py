"""Outlines that objects draw with (plain geometry, in the platform's math: drawing only)."""

from __future__ import annotations

from math import cos, sin


def wedge_points(x: float, y: float, r: float, a0: float, a1: float, segments: int = 8
                 ) -> list[tuple[float, float]]:
    """A pie slice from angle ``a0`` to ``a1`` (radians, counter-clockwise) as polygon points."""
    pts = [(x, y)]
    step = (a1 - a0) / segments
    for i in range(segments + 1):
        a = a0 + i * step
        pts.append((x + r * cos(a), y + r * sin(a)))
    return pts
