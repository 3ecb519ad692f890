"""Walls: ``LinearObstacleSim`` and ``LineSim`` (forage spec §2.8), and the line geometry they share
with the terrain strips (:mod:`tbsim.objects.terrain`).

A ``linearobject`` segment from (x1, y1) to (x2, y2) with half-width r. The nearest point of its
centre line is found as TeamBots found it, from a slope ``m`` and intercept ``b``:

* m := x2 − x1; **if m = 1 then m := 9999999827968.0** (the float literal 9999999999999f: the
  original guards ``== 1`` instead of ``== 0`` [quirk]) else m := (y2 − y1)/m (±∞ or NaN for a
  vertical segment, as Java divides); ``mrot := tan(atan(m) + π/2)``; ``b := y1 − m·x1``;
* |m| > 1e9: "vertical", the foot is (x1, from.y); |m| < 1e−7: "horizontal", (from.x, y1); else
  the intersection with the perpendicular through ``from``;
* clamped to the endpoint on that side if beyond both in x, then the same in y.

``get_center`` is the vector to that foot point; ``closest_point`` the same, shortened by r
(length 0 within r, direction kept). Both are obstacles for robots and squiggle balls (a
``LineSim``'s ``checkCollision`` is false, but N150 robots never call it).

Loaded with ``object`` instead of ``linearobject``, the original prints a three-line warning and
builds a segment from (x, y) of length r at angle theta with m = b = mrot = 0 (so "horizontal").
"""

from __future__ import annotations

import logging
import math
from math import copysign, sqrt

from tbsim import jmath as jm
from tbsim.geometry.polygon2 import edge_crosses
from tbsim.geometry.units import PI
from tbsim.geometry.vec2 import Vec2
from tbsim.objects.base import SimulatedObject

log = logging.getLogger("tbsim.objects")

#: ``9999999999999f`` widened to double: the slope used when x2 − x1 == 1
SLOPE_FOR_UNIT_DX = 9999999827968.0
#: ``999999999f`` widened to double: beyond it a slope counts as vertical
VERTICAL_SLOPE = 1.0e9
HORIZONTAL_SLOPE = 1e-7


def java_divide(a: float, b: float) -> float:
    """``a / b`` with Java's IEEE semantics (±∞, NaN) instead of ZeroDivisionError."""
    if b != 0.0:
        return a / b
    if a != a or a == 0.0:
        return math.nan
    return copysign(math.inf, a) * copysign(1.0, b)


def _tan(x: float) -> float:
    """Java's ``Math.tan`` in the mode in force (fdlibm in exact mode)."""
    return jm.tan(x)


def _atan(x: float) -> float:
    """Java's ``Math.atan`` in the mode in force (fdlibm in exact mode)."""
    return jm.atan(x)


class LineGeometry:
    """The centre line of a segment object: slope, intercept, perpendicular slope, foot points."""

    sx = sy = ex = ey = 0.0
    m = b = mrot = 0.0

    def _set_line(self, x1: float, y1: float, x2: float, y2: float) -> None:
        self.sx, self.sy, self.ex, self.ey = x1, y1, x2, y2
        m = x2 - x1
        if m == 1:
            m = SLOPE_FOR_UNIT_DX
        else:
            m = java_divide(y2 - y1, m)
        self.m = m
        # [port] Java's Math.tan/atan; tbsim.jmath provides them when it has fdlibm versions
        self.mrot = _tan(_atan(m) + PI / 2)
        self.b = y1 - m * x1

    def _set_degenerate(self, x: float, y: float, theta: float, length: float) -> None:
        """The wrong-arguments segment: from (x, y), ``length`` at ``theta``; m = b = mrot = 0."""
        end = Vec2(length, 0.0)
        end.sett(theta)
        end.add(Vec2(x, y))
        self.sx, self.sy, self.ex, self.ey = x, y, end.x, end.y
        self.m = self.b = self.mrot = 0.0

    @property
    def reach_box(self) -> tuple[float, float, float, float]:
        """(xlo, xhi, ylo, yhi): the closest-point length from P is at least P's distance to it.

        The foot point always lies in the segment's bounding box (it is clamped to the endpoints
        per axis), so the box grown by the half-width bounds ``closest_dist`` from below.
        """
        r = self.radius
        return (min(self.sx, self.ex) - r, max(self.sx, self.ex) + r,
                min(self.sy, self.ey) - r, max(self.sy, self.ey) + r)

    def foot(self, fx: float, fy: float) -> tuple[float, float]:
        """The nearest point of the centre line to (fx, fy), by the original's rules."""
        m = self.m
        sx = self.sx
        sy = self.sy
        if m > VERTICAL_SLOPE or m < -VERTICAL_SLOPE:
            x3 = sx
            y3 = fy
        elif abs(m) < HORIZONTAL_SLOPE:
            x3 = fx
            y3 = sy
        else:
            mrot = self.mrot
            b3 = fy - mrot * fx
            den = m - mrot
            x3 = SLOPE_FOR_UNIT_DX if den == 0 else (b3 - self.b) / den
            y3 = mrot * x3 + b3
        ex = self.ex
        ey = self.ey
        if x3 < sx and x3 < ex:
            x3, y3 = (sx, sy) if sx < ex else (ex, ey)
        elif x3 > sx and x3 > ex:
            x3, y3 = (sx, sy) if sx > ex else (ex, ey)
        if y3 < sy and y3 < ey:
            x3, y3 = (sx, sy) if sy < ey else (ex, ey)
        elif y3 > sy and y3 > ey:
            x3, y3 = (sx, sy) if sy > ey else (ex, ey)
        return x3, y3

    def line_vector(self, fx: float, fy: float) -> Vec2:
        """``VEC(x3 − from.x, y3 − from.y)``: from (fx, fy) to the nearest centre-line point."""
        x3, y3 = self.foot(fx, fy)
        return Vec2(x3 - fx, y3 - fy)

    def line_dist(self, fx: float, fy: float) -> float:
        x3, y3 = self.foot(fx, fy)
        dx = x3 - fx
        dy = y3 - fy
        return sqrt(dx * dx + dy * dy)

    def strip_vector(self, fx: float, fy: float) -> Vec2:
        """:meth:`line_vector` shortened by the half-width (0 within it, direction kept)."""
        v = self.line_vector(fx, fy)
        r = self.radius
        if v.r < r:
            v.setr(0.0)
        else:
            v.setr(v.r - r)
        return v

    def strip_dist(self, fx: float, fy: float) -> float:
        """Length of :meth:`strip_vector` (same bits), without building vectors."""
        d = self.line_dist(fx, fy)
        r = self.radius
        return 0.0 if d < r else d - r

    def outline(self) -> list[tuple[float, float]]:
        """The strip's four drawing corners, offset by r perpendicular to the segment."""
        dx = self.ex - self.sx
        dy = self.ey - self.sy
        length = sqrt(dx * dx + dy * dy)
        if length == 0:
            nx, ny = 0.0, self.radius
        else:
            nx = -dy / length * self.radius
            ny = dx / length * self.radius
        return [
            (self.sx + nx, self.sy + ny),
            (self.ex + nx, self.ey + ny),
            (self.ex - nx, self.ey - ny),
            (self.sx - nx, self.sy - ny),
        ]


class LinearObstacleSim(LineGeometry, SimulatedObject):
    """A wall segment (``EDU.cmu.cs.coral.simulation.LinearObstacleSim``)."""

    #: reads no dictionary / --set option (see tbsim.plugins.options)
    declared_options = ()

    is_obstacle = True
    java_name = "EDU.cmu.cs.coral.simulation.LinearObstacleSim"
    #: the first word of the wrong-arguments warning
    _warn_name = "LinearObstacleSim"

    def init_linear(self, x1, y1, x2, y2, radius, fg, bg, vision_class, id, seed):  # type: ignore[no-untyped-def]
        """The ``linearobject`` statement's initialisation."""
        SimulatedObject.init(self, (x1 + x2) / 2.0, (y1 + y2) / 2.0, 0.0, radius, fg, bg,
                             vision_class, id, seed)
        self._set_line(x1, y1, x2, y2)

    def init(self, x, y, theta, radius, fg, bg, vision_class, id, seed):  # type: ignore[no-untyped-def]
        """Loaded with ``object``: the original's warning and a degenerate segment."""
        log.warning(
            "%s: initialized with wrong arguments.\nuse `linearobject' declaration in description\n"
            "file instead of `object.'", self._warn_name,
        )
        SimulatedObject.init(self, x, y, theta, radius, fg, bg, vision_class, id, seed)
        self._set_degenerate(x, y, theta, radius)
        self.x = (self.sx + self.ex) / 2.0
        self.y = (self.sy + self.ey) / 2.0

    closest_point = LineGeometry.strip_vector
    closest_dist = LineGeometry.strip_dist
    get_center = LineGeometry.line_vector
    center_dist = LineGeometry.line_dist

    def check_collision_circle(self, cx: float, cy: float, radius: float) -> bool:
        """Closest point within ``radius`` (``≤``) of the circle's centre."""
        return self.closest_dist(cx, cy) <= radius

    def check_collision_polygon(self, verts: list[list[float]]) -> bool:
        """Whether a polygon edge crosses the centre line or either side line, each made
        longer by ``radius`` at both ends (the sides ``radius`` off the centre line)."""
        r = self.radius
        sx, sy, ex, ey = self.sx, self.sy, self.ex, self.ey
        t = Vec2(ex - sx, ey - sy).t
        ct = jm.cos(t)
        st = jm.sin(t)
        snx = sx - ct * r
        sny = sy - st * r
        enx = ex + ct * r
        eny = ey + st * r
        t1 = t + (PI / 2)
        t2 = t - (PI / 2)
        c1 = jm.cos(t1)
        s1_ = jm.sin(t1)
        c2 = jm.cos(t2)
        s2_ = jm.sin(t2)
        s1x = snx - c1 * r
        s1y = sny - s1_ * r
        s2x = snx - c2 * r
        s2y = sny - s2_ * r
        e1x = enx - c1 * r
        e1y = eny - s1_ * r
        e2x = enx - c2 * r
        e2y = eny - s2_ * r
        lines = ((s1x, s1y, e1x - s1x, e1y - s1y), (s2x, s2y, e2x - s2x, e2y - s2y),
                 (snx, sny, enx - snx, eny - sny))
        n = len(verts)
        for i in range(n):
            ax, ay = verts[i]
            bx, by = verts[(i + 1) % n]
            v2x = bx - ax
            v2y = by - ay
            for cx, cy, v1x, v1y in lines:
                if edge_crosses(cx, cy, v1x, v1y, ax, ay, v2x, v2y):
                    return True
        return False

    def draw(self, canvas) -> None:  # type: ignore[no-untyped-def]
        canvas.polygon(self.outline(), self.fg, self.bg)


class LineSim(LinearObstacleSim):
    """A ``LinearObstacleSim`` with line helpers; still an obstacle for N150 robots (§2.8)."""

    java_name = "EDU.cmu.cs.coral.simulation.LineSim"

    def evaluate(self, x: float) -> float:
        """y = m·x + b on the centre line."""
        return self.m * x + self.b

    def point_on_line(self, v: Vec2) -> bool:
        """As written in the original: true whenever m·x + b ≤ y + r or m·x + b ≥ y − r [quirk]."""
        y = self.m * v.x + self.b
        return y <= v.y + self.radius or y >= v.y - self.radius

    def check_collision_circle(self, cx: float, cy: float, radius: float) -> bool:
        return False  # as TeamBots' LineSim

    def check_collision_polygon(self, verts: list[list[float]]) -> bool:
        return False  # as TeamBots' LineSim

    def get_start(self) -> Vec2:
        return Vec2(self.sx, self.sy)

    def get_end(self) -> Vec2:
        return Vec2(self.ex, self.ey)
