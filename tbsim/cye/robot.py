"""``SimpleCyeSim``: CMU's Cye, a two-wheeled robot towing a trailer (TeamBots 2.0e).

The physics step, as the original computes it:

* a wheel-speed controller turns the desired heading and speed into right/left wheel speeds: at
  the desired heading both wheels run at speed × base speed; at speed 0 it spins on the spot at a
  quarter of the base speed; a turn of π/2 or more spins it the short way at full speed; smaller
  turns slow the inner wheel on a parabola of the heading error. Turns that would wrap the
  trailer's cord (trailer more than π/2 off the body, turning further away) are not allowed: the
  robot stops (speed ≤ 0) or only curves, with an inner wheel of at least 15 %;
* the heading changes by (right − left)·dt / 0.4127; the body moves by the mean wheel distance
  along the *new* heading; the trailer hitch moves with it and its heading trails the body's;
* the centre is kept inside the drawing bounds (±1000 m headless: TeamBots' GUI set them from
  the window; tbsim never lets drawing change the physics);
* collisions are tested on the polygons (body rectangle, five-sided trailer) at the tentative
  position, against every obstacle whose closest point is within 0.445 m of the tentative centre;
  a blocked move is refused and the heading changes are taken back;
* pushables within 0.445 m whose collision test hits the body or trailer are pushed with the
  robot's velocity (the ball decides what a push does).

Speed is in [−1, 1] (the Cye backs up); ``set_steer_heading`` never reverses.
"""

from __future__ import annotations

from math import sqrt
from typing import TYPE_CHECKING, Any

from tbsim import jmath as jm
from tbsim.communication import Transceiver
from tbsim.cye.body import LENGTH, CyeBody
from tbsim.cye.sensors import VISION_FOV_DEG, VISION_RANGE, CyeSensors
from tbsim.geometry.units import PI, clip_rad
from tbsim.geometry.vec2 import Vec2
from tbsim.objects.base import SimulatedObject
from tbsim.objects.robot import RobotCommon

if TYPE_CHECKING:
    from tbsim.kernel.world import World

MAX_TRANSLATION = 0.9144
MAX_STEER = 0.7854
#: the collision prefilter radius ("over exaggerated" in the original)
RADIUS = 0.445
HITCH_TO_TRAILER_WHEEL = 0.445 - 0.115
HEADLESS_BOUNDS = (-1000.0, 1000.0, -1000.0, 1000.0)
HALF_PI = PI / 2


def _dsignum(a: float) -> float:
    return -1.0 if a < 0.0 else 1.0


def _sgn(a: float) -> float:
    if a < 0.0:
        return -1.0
    if a > 0.0:
        return 1.0
    return 0.0


def _wrap_pi(a: float) -> float:
    """One correction into [−π, π] (the controller's, not a loop)."""
    if a > PI:
        return a - 2 * PI
    if a < -1 * PI:
        return a + 2 * PI
    return a


class SimpleCyeSim(CyeSensors, RobotCommon, SimulatedObject):
    """A simulated Cye (``EDU.cmu.cs.coral.abstractrobot.SimpleCyeSim``)."""

    #: reads no dictionary / --set option (see tbsim.plugins.options)
    declared_options = ()

    is_obstacle = True
    is_robot = True
    has_dynamics = True
    robot_kind = "SimpleCye"
    robot_kinds: tuple[str, ...] = ("SimpleCye",)
    java_name = "EDU.cmu.cs.coral.abstractrobot.SimpleCyeSim"

    RADIUS = RADIUS
    MAX_TRANSLATION = MAX_TRANSLATION
    MAX_STEER = MAX_STEER
    VISION_RANGE = VISION_RANGE
    VISION_FOV_DEG = VISION_FOV_DEG

    def __init__(self) -> None:
        super().__init__()
        self.radius = RADIUS  # an instance field: a class attribute would hide the typed one
        self.steer = Vec2(1.0, 0.0)
        self.trailer_steer = Vec2(1.0, 0.0)
        self.tx = 1.0
        self.ty = 0.0
        self.shape = CyeBody()
        self.left, self.right, self.bottom, self.top = HEADLESS_BOUNDS
        self._init_state()
        self._init_cye_sensors()
        self.transceiver = Transceiver(self)
        self.dictionary = None
        self._objects: list[Any] = []

    def _init_state(self) -> None:
        self.time = 0
        self.timed = 0.0
        self.desired_heading = 0.0
        self.desired_speed = 0.0
        self.base_speed = MAX_TRANSLATION
        self.in_reverse = False
        self.can_turn = True
        self.last_traversability = 1.0
        self.blocked_steps = 0
        self.display_string = "blank"

    def init(self, x, y, theta, radius, fg, bg, vision_class, id, seed):  # type: ignore[no-untyped-def]
        """The loader's ``init``: body and trailer at (x, y), both heading ``theta``."""
        super().init(x, y, theta, RADIUS, fg, bg, vision_class, id, seed)
        self.steer = Vec2(1.0, 0.0)
        self.steer.sett(theta)
        self.trailer_steer = Vec2(1.0, 0.0)
        self.trailer_steer.sett(theta)
        self.tx = x
        self.ty = y
        self.shape.update(x, y, self.steer.t, x, y, self.trailer_steer.t)
        self._init_state()

    def bind(self, world: "World") -> None:
        """Learn the world after loading: every object (file order), sensors, radio team."""
        self.world = world
        self._objects = list(world.objects)
        self._bind_cye_sensors(world)
        team = [o for o in world.objects if o.is_robot and o.vision_class == self.vision_class]
        self.transceiver.bind_team(team, team[0].id if team else 0)

    # -- the controller --------------------------------------------------------------------
    def _can_turn(self, between: float, hd: float) -> bool:
        ok = (abs(between) <= HALF_PI or (between <= -1 * PI / 2 and hd > 0.0)
              or (between >= PI / 2 and hd < 0.0))
        self.can_turn = ok
        return ok

    def _wheel_speeds(self) -> tuple[float, float]:
        """(right, left) wheel speeds in m/s."""
        ds = self.desired_speed
        base = self.base_speed
        st = self.steer.t
        hd = _wrap_pi(self.desired_heading - st)
        between = _wrap_pi(st - self.trailer_steer.t)
        if ds < 0.0:
            if self._can_turn(between, hd):
                return base * ds, base * ds
            return 0.0, 0.0
        if st == self.desired_heading:
            return ds * base, ds * base
        if ds == 0.0:
            if self._can_turn(between, hd):
                right = _dsignum(hd) * 0.25 * base
                return right, -1.0 * right
            return 0.0, 0.0
        ahd = abs(hd)
        if self._can_turn(between, hd):
            if ahd >= PI / 2:
                if ahd < PI:
                    right = _dsignum(hd) * ds * base
                else:
                    right = _dsignum(hd) * ds * base * -1
                return right, -1 * right
            low = 0.0 * ds
        else:
            low = 0.15 * ds
        prop = (-4 * (low - ds) / (PI * PI)) * (ahd * ahd) + (4 * (low - ds) / PI) * ahd + ds
        if _dsignum(hd) < 0.0:
            return base * prop, base * ds
        return base * ds, base * prop

    # -- physics ---------------------------------------------------------------------------
    def step(self, dt_ms: int, world: "World") -> None:
        self.time += dt_ms
        d = dt_ms / 1000
        self.timed += d
        right, left = self._wheel_speeds()
        ddr = right * d
        ddl = left * d
        steer = self.steer
        tsteer = self.trailer_steer
        dphi = (ddr - ddl) / LENGTH
        steer.sett(steer.t + dphi)
        half = (ddr + ddl) / 2
        disp = Vec2(steer.x, steer.y)
        disp.setx(half * jm.cos(steer.t))
        disp.sety(half * jm.sin(steer.t))
        sgn = _sgn(self.desired_speed)
        tdphi = -1 * sgn * disp.r * jm.sin(-steer.t + tsteer.t) / HITCH_TO_TRAILER_WHEEL
        tsteer.sett(tsteer.t + tdphi)
        tdisp = Vec2(tsteer.x, tsteer.y)
        tdisp.setx(sgn * disp.r * jm.cos(steer.t))
        tdisp.sety(sgn * disp.r * jm.sin(steer.t))
        tmove = Vec2(tdisp.x, tdisp.y)
        move = Vec2(disp.x, disp.y)
        velocity = Vec2(steer.x, steer.y)
        if d == 0.0:
            velocity.setr(0)
        else:
            velocity.setr(disp.r / d)
        pp = Vec2(self.x, self.y)
        tpp = Vec2(self.tx, self.ty)
        pp.add(move)
        if pp.x + RADIUS > self.right or pp.x - RADIUS < self.left:
            velocity.setr(0)
            move.setr(0)
            tmove.setr(0)
        if pp.y + RADIUS > self.top or pp.y - RADIUS < self.bottom:
            velocity.setr(0)
            move.setr(0)
            tmove.setr(0)
        moveok = True
        self.last_traversability = 1.0
        tpp.add(tmove)
        shape = self.shape
        shape.update(pp.x, pp.y, steer.t, tpp.x, tpp.y, tsteer.t)
        me = self.id
        px = pp.x
        py = pp.y
        for o in self._objects:
            if o.is_obstacle and o.id != me:
                if o.closest_dist(px, py) < RADIUS:
                    if o.check_collision_polygon(shape.body) or o.check_collision_polygon(shape.trailer):
                        moveok = False
                        break
            elif o.is_terrain:
                if o.closest_dist(px, py) == 0:
                    self.last_traversability = o.traversability
        if moveok:
            pos = Vec2(self.x, self.y)
            pos.add(move)
            self.x = pos.x
            self.y = pos.y
            tpos = Vec2(self.tx, self.ty)
            tpos.add(tmove)
            self.tx = tpos.x
            self.ty = tpos.y
        else:
            self.blocked_steps += 1
            steer.sett(steer.t - dphi)
            tsteer.sett(tsteer.t - tdphi)
            shape.update(self.x, self.y, steer.t, self.tx, self.ty, tsteer.t)
        x = self.x
        y = self.y
        for o in self._objects:
            if o.is_pushable and o.id != me:
                tmp = o.closest_point(x, y)
                if tmp.r < RADIUS:
                    if o.check_collision_polygon(shape.body):
                        o.push(tmp, velocity)
                    elif o.check_collision_polygon(shape.trailer):
                        o.push(o.closest_point(self.tx, self.ty).clone(), velocity)

    # -- motion actuators ------------------------------------------------------------------
    def set_steer_heading(self, t: int, heading: float) -> None:
        """Turn towards ``heading`` (clipped to [0, 2π)); the Cye never reverses to turn."""
        self.desired_heading = clip_rad(heading)

    def reset_steer_heading(self, heading: float) -> None:
        h = clip_rad(heading)
        if self.in_reverse:
            h = clip_rad(h + PI)
        self.steer.sett(h)

    def set_speed(self, t: int, speed: float) -> None:
        """Speed as a fraction of the base speed, clipped to [−1, 1] (backing up allowed)."""
        if speed > 1.0:
            speed = 1.0
        elif speed < -1.0:
            speed = -1.0
        self.desired_speed = speed

    def reset_position(self, p: Vec2) -> None:
        self.x = p.x
        self.y = p.y

    def get_command_error(self, t: int = -1) -> bool:
        """True when the last controller decision refused a turn (it would wrap the cord)."""
        return not self.can_turn

    def get_voltage(self, t: int = -1) -> float:
        return 12.0

    # -- object protocol -------------------------------------------------------------------
    def closest_point(self, fx: float, fy: float) -> Vec2:
        return self.shape.closest_point(fx, fy, self.x, self.y)

    def closest_dist(self, fx: float, fy: float) -> float:
        return self.shape.closest_point(fx, fy, self.x, self.y).r

    def center_dist(self, fx: float, fy: float) -> float:
        dx = self.x - fx
        dy = self.y - fy
        return sqrt(dx * dx + dy * dy)

    def check_collision_circle(self, cx: float, cy: float, radius: float) -> bool:
        return self.shape.disc_collides(cx, cy, radius)

    def check_collision_polygon(self, verts: list[list[float]]) -> bool:
        return self.shape.polygon_collides(verts)

    def report(self) -> dict[str, Any]:
        """Every Cye of the world: where it ended and how many moves its collision test refused
        (the kernel keeps the first robot's report, so each reports them all)."""
        world = getattr(self, "world", None)
        robots = [o for o in world.objects if isinstance(o, SimpleCyeSim)] if world else [self]
        return {"cye_robots": [
            {"id": o.id, "x": o.x, "y": o.y, "heading": o.steer.t,
             "trailer_x": o.tx, "trailer_y": o.ty, "trailer_heading": o.trailer_steer.t,
             "blocked_steps": o.blocked_steps}
            for o in robots
        ]}

    def draw(self, canvas) -> None:  # type: ignore[no-untyped-def]
        body, trailer = self.shape.outlines()
        canvas.polygon(trailer, self.fg, self.fg)
        canvas.polygon(body, self.fg, self.fg)
        t = self.steer.t
        half = 0.203 * 0.5
        canvas.line(self.x, self.y, self.x + half * jm.cos(t), self.y + half * jm.sin(t), self.bg, 1.0)
        pts = []
        centre = int(t * 360.0 / (2 * PI))
        for k in range(centre - VISION_FOV_DEG // 2, centre + VISION_FOV_DEG // 2 + 1, 5):
            a = k * 2 * PI / 360.0
            pts.append((self.x + VISION_RANGE * jm.cos(a), self.y + VISION_RANGE * jm.sin(a)))
        for (x1, y1), (x2, y2) in zip(pts, pts[1:]):
            canvas.line(x1, y1, x2, y2, self.bg, 1.0)

    @property
    def num(self) -> int:
        return self._player_number
