"""The Roads domain's robot: ``EDU.gatech.cc.is.abstractrobot.RescueVanSim``.

A car-sized robot (radius 2.5 m, up to 44 m/s) that drives over the road and terrain strips of
:mod:`tbsim.objects.terrain`. Its physics is the N150's without the turret, the gripper and
reverse gear (TeamBots' van never reverses: ``set_steer_heading`` only clips the heading):

* the body turns at most 0.7854 rad/s towards the desired heading;
* velocity = the body heading with length base_speed × last_traversability × desired_speed;
* the centre is clamped to the drawing bounds, ±100 000 m headless (the original only learnt the
  visible bounds when drawn; tbsim never lets drawing change the physics);
* all-or-nothing moves: a tentative centre closer than 2.5 m to an obstacle's surface refuses
  the move; the last terrain strip (before the first blocking obstacle, in file order) whose
  surface the tentative centre lies on sets the **next** step's speed factor: 1.5 on a road,
  2.0 on a highway, 0.5 on slow terrain, 0 on impassable terrain (a van that drives onto it
  never moves again);
* pushables within 2.5 m of the tentative centre are pushed out to 2.5 m.

Sensors: obstacles and kin as the N150's (:class:`tbsim.forage.sensors.N150Sensors`); vision
sees the centres of a class's objects within 1000 m, all round (no field of view). The van loads
up to 1000 pickupable objects within 200 m of its centre (``pickup``) and unloads them last in,
first out (``drop``). ``reset_position`` keeps TeamBots' bug: it sets x to the new y and leaves
y alone.
"""

from __future__ import annotations

from math import copysign
from typing import TYPE_CHECKING, Any

from tbsim import jmath as jm
from tbsim.communication import Transceiver
from tbsim.forage.robot import SimpleN150Sim, _recompute_polar, _velocity_and_move
from tbsim.forage.sensors import N150Sensors, reach_box
from tbsim.geometry.units import PI2, best_turn_rad, clip_rad
from tbsim.geometry.vec2 import Vec2
from tbsim.objects.base import CircularBody, SimulatedObject
from tbsim.objects.robot import RobotCommon

if TYPE_CHECKING:
    from tbsim.kernel.world import World

RADIUS = 2.5
MAX_TRANSLATION = 44.0
MAX_STEER = 0.7854
VISION_RANGE = 1000.0
VISION_FOV_DEG = 100
PICKUP_CAPTURE_RADIUS = 200.0
MAX_CAPACITY = 1000
#: the headless drawing bounds the physics clamps against (left, right, bottom, top)
HEADLESS_BOUNDS = (-100000.0, 100000.0, -100000.0, 100000.0)
#: slack of the box prefilters: larger than any rounding of the skipped comparisons
_MARGIN = 1e-9
#: the body outline in metres, nose towards +x (as the original draws it)
BODY = ((2.0, 1.2), (2.4, 0.8), (2.4, -0.8), (2.0, -1.2), (-2.4, -1.2), (-2.4, 1.2))


class RescueVanSim(N150Sensors, RobotCommon, CircularBody, SimulatedObject):
    """A rescue van (``EDU.gatech.cc.is.abstractrobot.RescueVanSim``)."""

    #: reads no dictionary / --set option (see tbsim.plugins.options)
    declared_options = ()

    is_obstacle = True
    is_robot = True
    has_dynamics = True
    robot_kind = "RescueVan"
    robot_kinds: tuple[str, ...] = ("RescueVan",)
    java_name = "EDU.gatech.cc.is.abstractrobot.RescueVanSim"

    RADIUS = RADIUS
    MAX_TRANSLATION = MAX_TRANSLATION
    MAX_STEER = MAX_STEER
    VISION_RANGE = VISION_RANGE
    VISION_FOV_DEG = VISION_FOV_DEG
    PICKUP_CAPTURE_RADIUS = PICKUP_CAPTURE_RADIUS
    MAX_CAPACITY = MAX_CAPACITY

    turret = 0.0  # N150Sensors' field; a van has no turret

    def __init__(self) -> None:
        super().__init__()
        self.radius = RADIUS  # an instance field: a class attribute would hide the typed one
        self.sx, self.sy, self.st, self.sr = 1.0, 0.0, 0.0, 1.0
        self.left, self.right, self.bottom, self.top = HEADLESS_BOUNDS
        self._init_state()
        self._init_sensors()
        self.transceiver = Transceiver(self)
        self.dictionary = None
        self.in_gripper = None

    def _init_state(self) -> None:
        self.time = 0
        self.timed = 0.0
        self.desired_heading = 0.0
        self.desired_speed = 0.0
        self.base_speed = MAX_TRANSLATION
        self.last_traversability = 1.0
        self.display_string = "blank"
        self.loaded: list[Any] = []
        #: metres driven (tbsim's addition, for the report)
        self.distance = 0.0
        self._vkey: Any = None
        self._vcache: Any = None

    def init(self, x, y, theta, radius, fg, bg, vision_class, id, seed):  # type: ignore[no-untyped-def]
        """The loader's ``init``: the radius argument is ignored, theta sets the body heading."""
        super().init(x, y, theta, RADIUS, fg, bg, vision_class, id, seed)
        self.sx, self.sy, self.st, self.sr = 1.0, 0.0, 0.0, 1.0
        self._sett_steer(theta)
        self._init_state()

    def bind(self, world: "World") -> None:
        """Learn the world after loading: obstacles, terrain, pushables, kin, radio team."""
        self.world = world
        others = [o for o in world.objects if o is not self]
        self._blockers = [(o, reach_box(o)) for o in others if o.is_obstacle]
        self._terrain = [(o, reach_box(o)) for o in others if not o.is_obstacle and o.is_terrain]
        self._pushables = [o for o in others if o.is_pushable]
        self._bind_sensors(world)
        team = [o for o in world.objects if o.is_robot and o.vision_class == self.vision_class]
        self.transceiver.bind_team(team, team[0].id if team else 0)
        self._fleet = [o for o in world.objects if isinstance(o, RescueVanSim)]

    #: ``steer.sett(t)``, the same as the forage robot's (the van is an N150 body)
    _sett_steer = SimpleN150Sim._sett_steer

    # -- physics ---------------------------------------------------------------------------
    def step(self, dt_ms: int, world: "World") -> None:
        self.time += dt_ms
        d = dt_ms / 1000.0
        self.timed = self.timed + d
        st = self.st
        sturn = best_turn_rad(st, self.desired_heading)
        lim = MAX_STEER * d
        if abs(sturn) > lim:
            sturn = -lim if sturn < 0 else lim
        nt = st + sturn
        # sett(st) with an unchanged, in-range angle rebuilds the same x, y: skipping it is exact
        if nt != st or copysign(1.0, nt) != copysign(1.0, st) or nt > PI2 or nt < 0:
            self._sett_steer(nt)
        speed = self.base_speed * self.last_traversability * self.desired_speed
        key = (self.sx, self.sy, speed, copysign(1.0, speed), dt_ms)
        if key == self._vkey:  # the same inputs give the same bits
            vx, vy, vt, vr, mvx, mvy, mvt, mvr = self._vcache
        else:
            vx, vy, vt, vr, mvx, mvy, mvt, mvr = _velocity_and_move(self.sx, self.sy, speed, d)
            self._vkey = key
            self._vcache = (vx, vy, vt, vr, mvx, mvy, mvt, mvr)
        x = self.x
        y = self.y
        ppx = x + mvx
        ppy = y + mvy
        if ppx + RADIUS > self.right or ppx - RADIUS < self.left:
            x = self.x = self.right - RADIUS if ppx + RADIUS > self.right else self.left + RADIUS
            vx = 0.0
            vt, vr = _recompute_polar(vx, vy, vt)
            mvx = 0.0
            mvt, mvr = _recompute_polar(mvx, mvy, mvt)
        if ppy + RADIUS > self.top or ppy - RADIUS < self.bottom:
            y = self.y = self.top - RADIUS if ppy + RADIUS > self.top else self.bottom + RADIUS
            vy = 0.0
            vt, vr = _recompute_polar(vx, vy, vt)
            mvy = 0.0
            mvt, mvr = _recompute_polar(mvx, mvy, mvt)
        ppx = x + mvx
        ppy = y + mvy
        blocker = _first_within(self._blockers, ppx, ppy, RADIUS)
        factor = 1.0
        for o, box in self._terrain:
            if blocker is not None and o.id > blocker:
                break
            if box is not None and (ppx < box[0] - _MARGIN or ppx > box[1] + _MARGIN
                                    or ppy < box[2] - _MARGIN or ppy > box[3] + _MARGIN):
                continue  # outside the grown box the closest point is longer than 0
            if o.closest_dist(ppx, ppy) == 0:
                factor = o.traversability
        self.last_traversability = factor
        if blocker is None:
            self.x = x + mvx
            self.y = y + mvy
            self.distance += mvr
        for o in self._pushables:
            if o.closest_dist(ppx, ppy) < RADIUS:
                tmp = o.closest_point(ppx, ppy)
                tmp.setr(RADIUS - tmp.r)
                o.push(tmp, Vec2.raw(vx, vy, vt, vr))

    # -- motion actuators --------------------------------------------------------------------
    def get_steer_heading(self, t: int = -1) -> float:
        """The body heading, in [0, 2π]."""
        return self.st

    def set_steer_heading(self, t: int, heading: float) -> None:
        """Turn towards ``heading`` (clipped to [0, 2π)); a van never reverses."""
        self.desired_heading = clip_rad(heading)

    def reset_steer_heading(self, heading: float) -> None:
        """Set the body heading at once."""
        self._sett_steer(clip_rad(heading))

    def reset_position(self, p: Vec2) -> None:
        """TeamBots' version: x becomes ``p.y``; y does not change [quirk]."""
        self.x = p.x
        self.x = p.y

    def set_gripper_height(self, t: int, h: float) -> None:
        """Not implemented in TeamBots."""

    # -- vision: all round, 1000 m -------------------------------------------------------------
    def get_visual_objects(self, t: int, channel: int) -> list[Vec2]:
        """Egocentric centre vectors of the objects of vision class ``channel`` within 1000 m."""
        if t > self._vis_last or channel != self._vis_channel or t == -1:
            if t != -1:
                self._vis_last = t
            self._vis_channel = channel
            px = self.x
            py = self.y
            self._vis = [o.get_center(px, py) for o in self._others
                         if o.vision_class == channel and o.center_dist(px, py) < VISION_RANGE]
        return [Vec2(v.x, v.y) for v in self._vis]

    # -- loading people ---------------------------------------------------------------------
    def get_num_objects_carrying(self, t: int = -1) -> int:
        """How many objects are loaded."""
        return len(self.loaded)

    def pickup(self, t: int = -1) -> bool:
        """Load the first pickupable, visible object (file order) within 200 m of the centre."""
        px = self.x
        py = self.y
        for o in self._others:
            if (o.center_dist(px, py) < PICKUP_CAPTURE_RADIUS and o.is_pickupable
                    and o.vision_class >= 0 and len(self.loaded) < MAX_CAPACITY):
                self.loaded.append(o)
                o.pick_up(self)
                return True
        return False

    def drop(self, t: int = -1) -> None:
        """Unload the last object loaded, at the van's centre."""
        if self.loaded:
            self.loaded.pop().put_down(self.x, self.y)

    # -- object protocol -----------------------------------------------------------------------
    def draw(self, canvas) -> None:  # type: ignore[no-untyped-def]
        """The body outline at its true size, nose along the heading."""
        self._draw_body(canvas, 1.0)

    def draw_icon(self, canvas) -> None:  # type: ignore[no-untyped-def]
        """TeamBots' ``view_icons`` drawing: the outline at 5 pixels per metre, whatever the zoom
        (a van is a speck on kuwait.dsc's 32 km map otherwise)."""
        self._draw_body(canvas, 5.0 * canvas.scale)

    def _draw_body(self, canvas, k: float) -> None:  # type: ignore[no-untyped-def]
        c = k * jm.cos(self.st)
        s = k * jm.sin(self.st)
        x = self.x
        y = self.y
        canvas.polygon([(x + bx * c - by * s, y + bx * s + by * c) for bx, by in BODY], self.fg, self.bg)

    @property
    def num(self) -> int:
        """What the robot-ids view shows: the player number."""
        return self._player_number

    def report(self) -> dict[str, Any]:
        """Every van of the world, reported once (by the first van): where it is, how far it
        drove, its speed factor and load (tbsim's addition; TeamBots measures nothing here)."""
        if not self._fleet or self._fleet[0] is not self:
            return {}
        return {"rescue_vans": [
            {"id": v.id, "x": v.x, "y": v.y, "heading": v.st, "distance_m": v.distance,
             "traversability": v.last_traversability, "loaded": len(v.loaded),
             "stuck": v.last_traversability == 0.0}
            for v in self._fleet
        ]}


def _first_within(blockers: list[tuple[Any, Any]], px: float, py: float, r: float) -> int | None:
    """The id of the first obstacle (file order) whose surface is closer than ``r`` to (px, py)."""
    reach = r + _MARGIN
    for o, box in blockers:
        if box is not None and (px < box[0] - reach or px > box[1] + reach
                                or py < box[2] - reach or py > box[3] + reach):
            continue
        if o.closest_dist(px, py) < r:
            return int(o.id)
    return None
