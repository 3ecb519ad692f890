"""The simulated-object protocol (TeamBots' ``SimulatedObject``, spec §4).

Every world object is created by its class's no-argument constructor and then ``init``-ed by the
loader with its .dsc numbers, a unique ``id`` (its index in the world, file order) and a seed.
Each step the kernel calls ``step(dt_ms, world)`` on every object in file order; objects resolve
their own collisions against the others' current state (there is no global solver).

Positions are kept as plain floats ``x, y`` for speed (typed fields of an extension type in the
compiled build: base.pxd; subclasses must not shadow them with class attributes); :meth:`closest_point` and
:meth:`get_center` build TeamBots ``Vec2`` results on demand. ``closest_dist`` is the length
of the closest-point vector without building it (the hot physics loops use it).
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

from tbsim.geometry.polygon2 import disc_hits_polygon
from tbsim.geometry.vec2 import Vec2

if TYPE_CHECKING:
    from tbsim.kernel.world import World
    from tbsim.render.canvas import Canvas

FAR = 99999999.0


class SimulatedObject:
    """Base class with the original's defaults: static, invisible to pushing, no collisions."""

    is_obstacle = False
    is_pushable = False
    is_pickupable = False
    is_robot = False
    #: True for ground strips (TeamBots' ``SimulatedTerrainObject``): robots standing on one
    #: (closest-point length 0) drive at speed × ``traversability`` in their next step
    is_terrain = False
    traversability = 1.0
    #: True when the closest point is "towards the centre, length max(0, dist − radius)", so
    #: physics loops may compute it inline from ``x``, ``y``, ``radius``
    circular = False
    #: True when the closest point is the vector to the centre (balls, attractors)
    centre_closest = False
    #: True when ``step`` does something; the kernel skips the step of static objects.
    has_dynamics = False
    #: Java class name, for messages.
    java_name = "SimulatedObject"

    def __init__(self) -> None:
        """The defaults before ``init``. (Instance fields, not class attributes: in the compiled
        build they are typed fields, which a class attribute of the same name would hide.)"""
        self.x = 0.0
        self.y = 0.0
        self.theta = 0.0
        self.radius = 0.0
        self.fg = 0x000000
        self.bg = 0x000000
        self.vision_class = 0
        self.id = -1
        self.seed = 0

    def init(self, x: float, y: float, theta: float, radius: float, fg: int, bg: int,
             vision_class: int, id: int, seed: int) -> None:
        """Called once by the loader (TeamBots' ``init``)."""
        self.x = x
        self.y = y
        self.theta = theta
        self.radius = radius
        self.fg = fg
        self.bg = bg
        self.vision_class = vision_class
        self.id = id
        self.seed = seed

    def step(self, dt_ms: int, world: "World") -> None:
        """Advance the dynamics by ``dt_ms`` milliseconds (TeamBots' ``takeStep``)."""

    def closest_point(self, fx: float, fy: float) -> Vec2:
        """Vector from (fx, fy) to the nearest point of this object's surface."""
        v = Vec2(self.x, self.y)
        v.sub(Vec2(fx, fy))
        return v

    def closest_dist(self, fx: float, fy: float) -> float:
        """Length of :meth:`closest_point` (same bits), without building vectors."""
        return self.closest_point(fx, fy).r

    def get_center(self, fx: float, fy: float) -> Vec2:
        """Vector from (fx, fy) to the centre (what vision and grippers measure)."""
        v = Vec2(self.x, self.y)
        v.sub(Vec2(fx, fy))
        return v

    def center_dist(self, fx: float, fy: float) -> float:
        """Length of :meth:`get_center` (same bits); objects override it to skip building vectors."""
        return self.get_center(fx, fy).r

    def get_position(self) -> Vec2:
        return Vec2(self.x, self.y)

    def push(self, d: Vec2, v: Vec2) -> None:
        """Displace by ``d`` and take velocity ``v`` (movable objects only)."""

    def pick_up(self, holder: object) -> None:
        """Gripper support (foraging)."""

    def put_down(self, x: float, y: float) -> None:
        """Gripper support (foraging)."""

    def receive(self, message: object) -> None:
        """Communication sink; only robots keep messages."""

    def quit(self) -> None:
        """Clean up (not called by the headless kernel, as in TeamBots)."""

    def check_collision_circle(self, cx: float, cy: float, radius: float) -> bool:
        """TeamBots' ``checkCollision(Circle2)`` (used by Cye robots and balls): none by default,
        as for TeamBots' attractors, terrain and lines."""
        return False

    def check_collision_polygon(self, verts: list[list[float]]) -> bool:
        """TeamBots' ``checkCollision(Polygon2)`` against mutable ``[x, y]`` vertices (see
        :mod:`tbsim.geometry.polygon2`); none by default."""
        return False

    def draw(self, canvas: "Canvas") -> None:
        """Draw this object (world coordinates)."""

    def state_text(self) -> str:
        """What the ``view_object_info`` flag shows next to the object."""
        return ""


class CircularBody:
    """Mixin: a disc of ``radius`` whose closest point from P is the vector from P towards its
    centre, of length max(0, dist − radius) (obstacles, robots). Sets ``circular`` so the physics
    loops may compute the same length inline from ``x``, ``y`` and ``radius``."""

    circular = True

    def closest_point(self, fx: float, fy: float) -> Vec2:
        v = Vec2(self.x, self.y)  # type: ignore[attr-defined]
        v.sub(Vec2(fx, fy))
        r = self.radius  # type: ignore[attr-defined]
        if v.r < r:
            v.setr(0.0)
        else:
            v.setr(v.r - r)
        return v

    def closest_dist(self, fx: float, fy: float) -> float:
        dx = self.x - fx  # type: ignore[attr-defined]
        dy = self.y - fy  # type: ignore[attr-defined]
        d = math.sqrt(dx * dx + dy * dy)
        r = self.radius  # type: ignore[attr-defined]
        return 0.0 if d < r else d - r

    def check_collision_circle(self, cx: float, cy: float, radius: float) -> bool:
        """Closest point within ``radius`` (``≤``) of the circle's centre."""
        return self.closest_dist(cx, cy) <= radius

    def check_collision_polygon(self, verts: list[list[float]]) -> bool:
        """The disc-against-polygon test, mutating ``verts`` as TeamBots does."""
        return disc_hits_polygon(verts, self.x, self.y, self.radius)  # type: ignore[attr-defined]


class CentreBody:
    """Mixin: an object whose closest point from P is the vector to its centre, its radius
    ignored (balls, bins). Sets ``centre_closest`` so the push loops may inline the distance."""

    centre_closest = True

    def closest_point(self, fx: float, fy: float) -> Vec2:
        v = Vec2(self.x, self.y)  # type: ignore[attr-defined]
        v.sub(Vec2(fx, fy))
        return v

    def closest_dist(self, fx: float, fy: float) -> float:
        dx = self.x - fx  # type: ignore[attr-defined]
        dy = self.y - fy  # type: ignore[attr-defined]
        return math.sqrt(dx * dx + dy * dy)

    get_center = closest_point
    center_dist = closest_dist
