"""The sensor side of the N150 robots' API (forage spec §1.3, §1.5): what a control system reads.

Caching rule: a cache refreshes when ``ts > last_ts`` or ``ts == -1``; ``last_ts`` advances only
for ``ts != -1``. Obstacles, vision and kin start with ``last_ts`` 0, so they are **empty at
ts = 0**; the gripper sensor starts at −1, so it is current at ts = 0. Vision also refreshes when
the channel differs from the last call's (initially 0).

* obstacles: the closest-point vector of every obstacle but itself, in file order, kept when
  shorter than the obstacle range (1.0 m by default); returned as fresh ``Vec2(x, y)`` copies;
* vision, per channel (vision class): the egocentric centre vectors of the objects of that class,
  in file order, kept when strictly closer than 1.4 m and strictly within ±50° of the **turret**
  heading; fresh copies; no noise (``vision_noise`` has no effect on this robot), no occlusion;
* gripper: the class of the held object, else of the first object of class ≥ 0 (pickupable or
  not: bins count) whose centre is within 0.06 m of the gripper point, else −1;
* kin: the closest-point vectors of the robots with the same (teammates) / another (opponents)
  vision class within 4.0 m; the cached list itself is returned.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

from tbsim import jmath as jm
from tbsim.geometry.units import PI2, best_turn_rad
from tbsim.geometry.vec2 import Vec2
from tbsim.objects.base import SimulatedObject

if TYPE_CHECKING:
    from tbsim.kernel.world import World

RADIUS = 0.247
VISION_RANGE = 1.4
VISION_FOV_DEG = 100
#: half of 2π·100/360
VISION_HALF_FOV = 0.8726646259971648
GRIPPER_CAPTURE_RADIUS = 0.06
OBSTACLE_RANGE = 1.0
KIN_RANGE = 4.0


#: slack added to range prefilters so that rounding can never skip an object in range
_MARGIN = 1e-9


def reach_box(o: Any) -> tuple[float, float, float, float] | None:
    """An object's ``reach_box`` (a box its closest points lie in), if it declares one."""
    box = getattr(o, "reach_box", None)
    return tuple(box) if box is not None else None  # type: ignore[return-value]


def has_centre_rule(o: Any) -> bool:
    """Whether ``o.get_center`` is the vector to (o.x, o.y) (or "far away" while held)."""
    flag = getattr(o, "center_rule", None)
    if flag is not None:
        return bool(flag)
    return type(o).get_center is SimulatedObject.get_center


class N150Sensors:
    """Mixin of :class:`tbsim.forage.robot.SimpleN150Sim`: sensors and their caches."""

    x: float
    y: float
    turret: float
    id: int
    vision_class: int
    in_gripper: Any
    VISION_RANGE = VISION_RANGE

    def _init_sensors(self) -> None:
        self.obstacle_range = OBSTACLE_RANGE
        self.kin_range = KIN_RANGE
        self._obst_last = 0
        self._obst: list[Vec2] = []
        self._vis_last = 0
        self._vis_channel = 0
        self._vis: list[Vec2] = []
        self._grip_last = -1
        self._grip_class = -1
        self._mates_last = 0
        self._mates: list[Vec2] = []
        self._opps_last = 0
        self._opps: list[Vec2] = []
        # what the world holds, from bind(): empty until then (Init() sees an empty world)
        self._others: list[Any] = []
        self._centred: list[tuple[Any, bool]] = []
        self._vision_groups: dict[int, list[tuple[Any, bool]]] = {}
        self._pickupables: list[tuple[Any, bool]] = []
        self._obstacles: list[Any] = []
        self._mate_robots: list[Any] = []
        self._opp_robots: list[Any] = []
        self._player_number = 0

    def _bind_sensors(self, world: "World") -> None:
        objs = [o for o in world.objects if o is not self]
        self._others = objs
        # (object, whether get_center is the centre rule): then |x − fx| bounds its length from
        # below, and the loops skip far objects without computing anything
        self._centred = [(o, has_centre_rule(o)) for o in objs]
        # per obstacle: its radius if its closest point is "towards the centre, minus the
        # radius", else the box its closest points lie in (or None)
        self._obstacles = [
            (o, o.radius, None) if getattr(o, "circular", False) else (o, None, reach_box(o))
            for o in objs if o.is_obstacle
        ]
        # vision candidates per class; objects leave a class only by a put-down, to −1, so a
        # group stays a superset of its class (members are re-checked at every call)
        groups: dict[int, list[tuple[Any, bool]]] = {}
        for entry in self._centred:
            groups.setdefault(entry[0].vision_class, []).append(entry)
        self._vision_groups = groups
        self._pickupables = [e for e in self._centred if e[0].is_pickupable]
        robots = [o for o in objs if o.is_robot]
        vc = self.vision_class
        self._mate_robots = [r for r in robots if r.vision_class == vc]
        self._opp_robots = [r for r in robots if r.vision_class != vc]
        self._player_number = self.id % (len(self._mate_robots) + 1)

    # -- headings -------------------------------------------------------------------------
    def get_steer_heading(self, t: int = -1) -> float:
        """The body heading, in [0, 2π] (not flipped when driving in reverse)."""
        return self.st  # type: ignore[attr-defined,no-any-return]

    def get_turret_heading(self, t: int = -1) -> float:
        """The turret heading (the raw .dsc theta until the first step, then in [0, 2π))."""
        return self.turret

    def gripper_point(self) -> tuple[float, float]:
        """position + Vec2 of length 0.247 at the turret angle (computed at call time)."""
        t = self.turret
        while t > PI2:
            t -= PI2
        while t < 0:
            t += PI2
        return RADIUS * jm.cos(t) + self.x, RADIUS * jm.sin(t) + self.y

    # -- obstacles ---------------------------------------------------------------------------
    def get_obstacles(self, t: int) -> list[Vec2]:
        """Closest-point vectors of every obstacle in range (robots, discs, walls, polygons)."""
        if t > self._obst_last or t == -1:
            px = self.x
            py = self.y
            rng = self.obstacle_range
            reach = rng + _MARGIN
            found = []
            for o, r, box in self._obstacles:
                if r is not None:
                    lim = r + reach
                    dx = o.x - px
                    if dx > lim or dx < -lim:
                        continue
                    dy = o.y - py
                    if dy > lim or dy < -lim:
                        continue
                elif box is not None and (px < box[0] - reach or px > box[1] + reach
                                          or py < box[2] - reach or py > box[3] + reach):
                    continue
                if o.closest_dist(px, py) < rng:
                    found.append(o.closest_point(px, py))
            self._obst = found
            if t != -1:
                self._obst_last = t
        return [Vec2(c.x, c.y) for c in self._obst]

    def set_obstacle_max_range(self, r: float) -> None:
        """Range (m) of :meth:`get_obstacles` (default 1.0)."""
        self.obstacle_range = r

    # -- vision ------------------------------------------------------------------------------
    def get_visual_objects(self, t: int, channel: int) -> list[Vec2]:
        """Egocentric centre vectors of the objects of vision class ``channel`` in view."""
        if t > self._vis_last or channel != self._vis_channel or t == -1:
            self._vis_channel = channel
            if t != -1:
                self._vis_last = t
            px = self.x
            py = self.y
            turret = self.turret
            seen = []
            lim = self.VISION_RANGE  # 1.4 m; CaptureSim sees 30 m
            candidates = self._vision_groups.get(channel, ())
            if channel == -1:
                candidates = self._centred  # put-downs join class −1: look at everything
            for o, centred in candidates:
                if o.vision_class != channel:
                    continue
                if centred:
                    dx = o.x - px
                    if dx >= lim or dx <= -lim:
                        continue
                    dy = o.y - py
                    if dy >= lim or dy <= -lim:
                        continue
                if o.center_dist(px, py) < lim:
                    v = o.get_center(px, py)
                    if abs(best_turn_rad(turret, v.t)) < VISION_HALF_FOV:
                        seen.append(v)
            self._vis = seen
        return [Vec2(v.x, v.y) for v in self._vis]

    def set_vision_noise(self, mean: float, stddev: float, seed: int) -> None:
        """Empty in TeamBots: vision noise has no effect on N150 robots."""

    def get_visual_sizes(self, t: int, channel: int) -> list[float]:
        return []

    def get_visual_axes(self, t: int, channel: int) -> list[float]:
        return []

    # -- gripper sensor ----------------------------------------------------------------------
    def get_object_in_gripper(self, t: int) -> int:
        """Vision class of what is in (or at) the gripper, or −1."""
        if t > self._grip_last or t == -1:
            if t != -1:
                self._grip_last = t
            held = self.in_gripper
            if held is not None:
                found = held.vision_class
            else:
                gx, gy = self.gripper_point()
                at = self._at_gripper(gx, gy, False)
                found = -1 if at is None else at.vision_class
            self._grip_class = found
        return self._grip_class

    def _at_gripper(self, gx: float, gy: float, pickupable: bool) -> Any:
        """The first object in file order of class ≥ 0 (and pickupable, if asked) whose centre is
        within 0.06 m of (gx, gy), or None."""
        lim = GRIPPER_CAPTURE_RADIUS
        for o, centred in (self._pickupables if pickupable else self._centred):
            if centred:
                dx = o.x - gx
                if dx >= lim or dx <= -lim:
                    continue
                dy = o.y - gy
                if dy >= lim or dy <= -lim:
                    continue
            if (o.center_dist(gx, gy) < lim and o.vision_class >= 0
                    and (o.is_pickupable or not pickupable)):
                return o
        return None

    # -- kin -----------------------------------------------------------------------------------
    def _kin(self, robots: list[Any]) -> list[Vec2]:
        px = self.x
        py = self.y
        rng = self.kin_range
        return [r.closest_point(px, py) for r in robots if r.closest_dist(px, py) < rng]

    def get_teammates(self, t: int) -> list[Vec2]:
        """Closest-point vectors of the teammates in range (the cached list itself)."""
        if t > self._mates_last or t == -1:
            self._mates = self._kin(self._mate_robots)
            if t != -1:
                self._mates_last = t
        return self._mates

    def get_opponents(self, t: int) -> list[Vec2]:
        """Closest-point vectors of the other robots in range (the cached list itself)."""
        if t > self._opps_last or t == -1:
            self._opps = self._kin(self._opp_robots)
            if t != -1:
                self._opps_last = t
        return self._opps

    def set_kin_max_range(self, r: float) -> None:
        """Range (m) of teammates / opponents (default 4.0)."""
        self.kin_range = r
