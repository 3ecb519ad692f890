"""TeamBots' ``Polygon2`` tests, on vertex lists ``[[x, y], ...]`` that callers may mutate.

The Cye robot's body and trailer are polygons, and TeamBots' collision tests between polygons and
circles *modify the vertices they test* (``v.sub(c); ...; v.add(c)``, sometimes returning before
the ``add``). The rounding that leaves behind changes later closest points, so the vertices here
are mutable ``[x, y]`` lists and the functions mutate them exactly as the original does. Only
``x`` and ``y`` of a vertex are ever read, so the polar half of Java's ``Vec2`` is not kept.
"""

from __future__ import annotations

from math import copysign, inf, nan, sqrt

Vertices = list[list[float]]

#: the open range of the edge parameters that counts as an intersection
_LO = 0.005
_HI = 0.995


def point_within(verts: Vertices, px: float, py: float) -> bool:
    """``pointWithinPolygon``: no edge (clockwise order) has the point strictly to its left."""
    n = len(verts)
    for i in range(n):
        ax, ay = verts[i]
        bx, by = verts[(i + 1) % n]
        if (py - ay) * (bx - ax) - (px - ax) * (by - ay) > 0:
            return False
    return True


def segment_crosses(verts: Vertices, ax: float, ay: float, bx: float, by: float) -> bool:
    """``lineIntersectsWithPolygon``: whether segment A→B crosses an edge, both parameters in
    (0.005, 0.995) (touching near an end does not count; parallel edges give NaN/∞: no)."""
    v2x = bx - ax
    v2y = by - ay
    n = len(verts)
    for i in range(n):
        cx, cy = verts[i]
        dx, dy = verts[(i + 1) % n]
        if edge_crosses(cx, cy, dx - cx, dy - cy, ax, ay, v2x, v2y):
            return True
    return False


def edge_crosses(cx: float, cy: float, v1x: float, v1y: float,
                 ax: float, ay: float, v2x: float, v2y: float) -> bool:
    """Whether C + t·V1 meets A + s·V2 with both t and s in (0.005, 0.995)."""
    denom = -v1x * v2y + v1y * v2x
    t = java_div(-1.0 * v2y * (ax - cx) + v2x * (ay - cy), denom)
    s = java_div(-1.0 * v1y * (ax - cx) + v1x * (ay - cy), denom)
    return _LO < t < _HI and _LO < s < _HI


def polygons_cross(a: Vertices, b: Vertices) -> bool:
    """Whether an edge of ``b`` crosses ``a`` (``checkCollision(Polygon2)`` of a polygon body)."""
    n = len(b)
    for i in range(n):
        ax, ay = b[i]
        bx, by = b[(i + 1) % n]
        if segment_crosses(a, ax, ay, bx, by):
            return True
    return False


def disc_hits_polygon(verts: Vertices, px: float, py: float, radius: float) -> bool:
    """A disc's ``checkCollision(Polygon2)`` (obstacles, N150 and SocSmall robots, Cye balls),
    mutating ``verts`` as the original does.

    Per edge (v1, v2): both vertices are moved by −P; if either is then strictly within
    ``radius`` of P the answer is yes *and they stay moved*; otherwise they are moved back by +P
    (rounding may leave them a bit off), and the edge's nearest point (projection, unclamped)
    counts if strictly within ``radius`` with the parameter strictly between 0 and 1.
    """
    n = len(verts)
    for i in range(n):
        v1 = verts[i]
        v2 = verts[(i + 1) % n]
        x1 = v1[0] = v1[0] - px
        y1 = v1[1] = v1[1] - py
        x2 = v2[0] = v2[0] - px
        y2 = v2[1] = v2[1] - py
        if sqrt(x1 * x1 + y1 * y1) < radius or sqrt(x2 * x2 + y2 * y2) < radius:
            return True
        x1 = v1[0] = x1 + px
        y1 = v1[1] = y1 + py
        x2 = v2[0] = x2 + px
        y2 = v2[1] = y2 + py
        ex = x2 - x1
        ey = y2 - y1
        wx = px - x1
        wy = py - y1
        scale = java_div(ex * wx + ey * wy, ex * ex + ey * ey)
        cx = (scale * ex + x1) - px
        cy = (scale * ey + y1) - py
        if sqrt(cx * cx + cy * cy) < radius and 0.0 < scale < 1.0:
            return True
    return False


def java_div(a: float, b: float) -> float:
    """``a / b`` with Java's IEEE results when b is ±0 (±∞, or NaN for 0/0 and NaN)."""
    if b != 0.0:
        return a / b
    if a != a or a == 0.0:
        return nan
    return copysign(inf, a) * copysign(1.0, b)
