"""The Cye's outline: a 0.23 × 0.4127 m body rectangle and a five-sided trailer (``Polygon2``s).

TeamBots rebuilds both polygons from a centre and the two headings before every collision test
(``updatePolys``) and tests them against obstacles and the ball. Other objects' tests mutate the
vertices (see :mod:`tbsim.geometry.polygon2`), so :class:`CyeBody` keeps them as mutable lists,
and its own circle test mutates them the way the original's ``checkCollision(Circle2)`` does.
"""

from __future__ import annotations

from math import sqrt

from tbsim.geometry.polygon2 import (
    Vertices,
    disc_hits_polygon,
    java_div,
    point_within,
    segment_crosses,
)
from tbsim.geometry.units import PI2
from tbsim.geometry.vec2 import Vec2

WIDTH = 2 * 0.115
LENGTH = 0.4127
TRAILER_LENGTH = 0.445
TRAILER_WIDTH = 0.386
TRAILER_FRONT = 0.115

#: body corners relative to the centre, heading 0, in the order the collision polygon uses
BODY_CORNERS = (
    (WIDTH / 2, LENGTH / 2),
    (WIDTH / 2, -1 * LENGTH / 2),
    (-1 * WIDTH / 2, -1 * LENGTH / 2),
    (-1 * WIDTH / 2, LENGTH / 2),
)
#: trailer corners relative to the hitch, heading 0
TRAILER_CORNERS = (
    (TRAILER_FRONT, 0.0),
    (-1 * TRAILER_FRONT, -1 * TRAILER_WIDTH / 2),
    (-1 * TRAILER_LENGTH, -1 * TRAILER_WIDTH / 2),
    (-1 * TRAILER_LENGTH, TRAILER_WIDTH / 2),
    (-1 * TRAILER_FRONT, TRAILER_WIDTH / 2),
)


def _outline(corners: tuple[tuple[float, float], ...], heading: float,
             cx: float, cy: float) -> Vertices:
    """Each corner turned by ``heading`` (``sett(t + heading)``, minus 2π once if ≥ 2π, then
    ``sett``'s own loops) and moved to (cx, cy)."""
    out = []
    for x, y in corners:
        v = Vec2(x, y)
        a = v.t + heading
        if a >= PI2:
            a -= PI2
        v.sett(a)
        out.append([v.x + cx, v.y + cy])
    return out


class CyeBody:
    """Body and trailer polygons of one Cye robot (``cyeBody`` and ``trailer``)."""

    __slots__ = ("body", "trailer")

    def __init__(self) -> None:
        self.body: Vertices = []
        self.trailer: Vertices = []

    def update(self, x: float, y: float, heading: float,
               tx: float, ty: float, trailer_heading: float) -> None:
        """``updatePolys``: rebuild both outlines at the body centre and the trailer hitch."""
        self.body = _outline(BODY_CORNERS, heading, x, y)
        self.trailer = _outline(TRAILER_CORNERS, trailer_heading, tx, ty)

    def closest_point(self, fx: float, fy: float, cx: float, cy: float) -> Vec2:
        """Vector from (fx, fy) to the nearest edge point of body or trailer; the vector to the
        centre (cx, cy) unless some edge point is at least as close (``≤``, last one wins)."""
        best = None
        dx = cx - fx
        dy = cy - fy
        dist = sqrt(dx * dx + dy * dy)
        for verts in (self.body, self.trailer):
            n = len(verts)
            for i in range(n):
                x1, y1 = verts[i]
                x2, y2 = verts[(i + 1) % n]
                ex = x2 - x1
                ey = y2 - y1
                scale = java_div(ex * (fx - x1) + ey * (fy - y1), ex * ex + ey * ey)
                if scale <= 0.0:
                    ox, oy = 0.0, 0.0
                elif scale >= 1.0:
                    ox, oy = ex, ey
                else:
                    ox, oy = scale * ex, scale * ey
                px = ox + x1
                py = oy + y1
                rx = px - fx
                ry = py - fy
                r = sqrt(rx * rx + ry * ry)
                if r <= dist:
                    dist = r
                    best = (ox, oy, x1, y1)
        if best is None:
            v = Vec2(cx, cy)
            v.sub(Vec2(fx, fy))
            return v
        ox, oy, x1, y1 = best
        # rebuilt with Vec2's own rules, so that a zero-length result keeps the heading Java's has
        v = Vec2(ox, oy)
        v.add(Vec2(x1, y1))
        v.sub(Vec2(fx, fy))
        return v.clone()

    def disc_collides(self, px: float, py: float, radius: float) -> bool:
        """``checkCollision(Circle2)``, mutating the outlines as the original does.

        Body edges: the disc test of :func:`tbsim.geometry.polygon2.disc_hits_polygon` (strict
        comparisons). Trailer edges: the projection point must be within ``radius`` (``≤``), and
        then a vertex within ``radius`` (``≤``) or the point inside the trailer counts; both
        vertices are left moved by −P after that test, whatever its outcome.
        """
        if disc_hits_polygon(self.body, px, py, radius):
            return True
        verts = self.trailer
        n = len(verts)
        for i in range(n):
            v1 = verts[i]
            v2 = verts[(i + 1) % n]
            x1, y1 = v1
            ex = v2[0] - x1
            ey = v2[1] - y1
            scale = java_div(ex * (px - x1) + ey * (py - y1), ex * ex + ey * ey)
            cx = (scale * ex + x1) - px
            cy = (scale * ey + y1) - py
            if sqrt(cx * cx + cy * cy) <= radius:
                qx = cx + px
                qy = cy + py
                a1 = v1[0] = v1[0] - px
                b1 = v1[1] = v1[1] - py
                a2 = v2[0] = v2[0] - px
                b2 = v2[1] = v2[1] - py
                if (sqrt(a1 * a1 + b1 * b1) <= radius or sqrt(a2 * a2 + b2 * b2) <= radius
                        or point_within(verts, qx, qy)):
                    return True
        return False

    def polygon_collides(self, other: Vertices) -> bool:
        """``checkCollision(Polygon2)``: an edge of ``other`` crosses the body or the trailer."""
        n = len(other)
        for i in range(n):
            ax, ay = other[i]
            bx, by = other[(i + 1) % n]
            if segment_crosses(self.body, ax, ay, bx, by) or segment_crosses(self.trailer, ax, ay, bx, by):
                return True
        return False

    def outlines(self) -> tuple[list[tuple[float, float]], list[tuple[float, float]]]:
        """Body and trailer outlines as point tuples (for drawing)."""
        return [(x, y) for x, y in self.body], [(x, y) for x, y in self.trailer]
