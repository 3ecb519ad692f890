"""``PolygonObstacleSim``: a square obstacle of half-side r, rotated by theta (forage spec §2.7).

Vertices: (±h, ±h) with h = |sqrt(r·r + r·r)·cos(π/4)| (sin for y), in the order (h, h),
(h, −h), (−h, −h), (−h, h); each is turned by ``sett(t + theta)`` (minus 2π once if ≥ 2π) and
moved to (x, y).

Closest point from P: start with the vector to the **centre**, then for each edge in order take
its nearest point (projection clamped to the edge; an end is computed as ``a + 0`` or
``(b − a) + a``, as the original does) if it is at least as close (``≤``). So from
inside, near the centre, the centre itself wins (length 0 exactly at the centre), and the vector
is never shortened by a radius. Vision sees the centre. The collision tests of Cye robots and
balls (``checkCollision``) are provided; the circle test mutates the vertices as the original's
does, and the edges are rebuilt from them.
"""

from __future__ import annotations

from math import sqrt

from tbsim import jmath as jm
from tbsim.geometry.polygon2 import disc_hits_polygon, polygons_cross
from tbsim.geometry.units import PI, PI2
from tbsim.geometry.vec2 import Vec2
from tbsim.objects.base import SimulatedObject


class PolygonObstacleSim(SimulatedObject):
    #: reads no dictionary / --set option (see tbsim.plugins.options)
    declared_options = ()
    is_obstacle = True
    java_name = "EDU.cmu.cs.coral.simulation.PolygonObstacleSim"

    vertices: tuple[tuple[float, float], ...] = ()

    def init(self, x, y, theta, radius, fg, bg, vision_class, id, seed):  # type: ignore[no-untyped-def]
        super().init(x, y, theta, radius, fg, bg, vision_class, id, seed)
        diag = sqrt(radius * radius + radius * radius)
        hx = abs(diag * jm.cos(PI / 4))
        hy = abs(diag * jm.sin(PI / 4))
        verts = []
        for vx, vy in ((hx, hy), (hx, -hy), (-hx, -hy), (-hx, hy)):
            v = Vec2(vx, vy)
            t = v.t + theta
            if t >= PI2:
                t -= PI2
            v.sett(t)
            v.add(Vec2(x, y))
            verts.append((v.x, v.y))
        self._set_vertices(verts)

    def _set_vertices(self, verts: list[tuple[float, float]]) -> None:
        self.vertices = tuple((x, y) for x, y in verts)
        # edges as (v1x, v1y, v2x, v2y, ex, ey, e·e)
        edges = []
        for i in range(4):
            ax, ay = verts[i]
            bx, by = verts[(i + 1) % 4]
            ex = bx - ax
            ey = by - ay
            edges.append((ax, ay, bx, by, ex, ey, ex * ex + ey * ey))
        self._edges = tuple(edges)

    @property
    def reach_box(self) -> tuple[float, float, float, float]:
        """(xlo, xhi, ylo, yhi) of the vertices: every candidate point (centre, edge points) is
        inside, so the closest-point length from P is at least P's distance to the box."""
        xs = [x for x, _ in self.vertices]
        ys = [y for _, y in self.vertices]
        return min(xs), max(xs), min(ys), max(ys)

    def _closest(self, fx: float, fy: float) -> tuple[float, float, float]:
        """The winning candidate point (cx, cy) and its distance from (fx, fy)."""
        cx = self.x
        cy = self.y
        dx = cx - fx
        dy = cy - fy
        best = sqrt(dx * dx + dy * dy)
        for ax, ay, bx, by, ex, ey, ee in self._edges:
            if ee == 0.0:  # 0/0 is NaN in Java: a degenerate edge never wins
                continue
            s = (ex * (fx - ax) + ey * (fy - ay)) / ee
            if s <= 0:
                px, py = ax, ay
            elif s >= 1:  # (b − a) + a, which need not be b exactly
                px = ex + ax
                py = ey + ay
            else:
                px = ax + s * ex
                py = ay + s * ey
            dx = px - fx
            dy = py - fy
            d = sqrt(dx * dx + dy * dy)
            if d <= best:
                best = d
                cx, cy = px, py
        return cx, cy, best

    def closest_point(self, fx: float, fy: float) -> Vec2:
        cx, cy, _ = self._closest(fx, fy)
        v = Vec2(cx, cy)
        v.sub(Vec2(fx, fy))
        return v

    def closest_dist(self, fx: float, fy: float) -> float:
        return self._closest(fx, fy)[2]

    def check_collision_circle(self, cx: float, cy: float, radius: float) -> bool:
        """The disc-against-polygon test on this body's own vertices, which it mutates."""
        body = [list(v) for v in self.vertices]
        hit = disc_hits_polygon(body, cx, cy, radius)
        if [tuple(v) for v in body] != list(self.vertices):
            self._set_vertices([tuple(v) for v in body])  # type: ignore[misc]
        return hit

    def check_collision_polygon(self, verts: list[list[float]]) -> bool:
        """Whether an edge of ``verts`` crosses this body."""
        return polygons_cross([list(v) for v in self.vertices], verts)

    def draw(self, canvas) -> None:  # type: ignore[no-untyped-def]
        canvas.polygon(self.vertices, self.fg, self.bg)
