"""The Nomad 150 robots: ``SimpleN150Sim`` and ``MultiForageN150Sim`` (forage spec §1).

``MultiForageN150Sim`` is ``SimpleN150Sim`` unchanged; only the declared interface differs
(``MultiForageN150`` = SimpleN150 + vision + gripper + kin + radio), which decides which control
systems accept it. The physics step (§1.4):

* body and turret turn at most 0.7854 rad/s each (the turret is clipped to [0, 2π));
* velocity = the body heading with length base_speed × last_traversability × desired_speed,
  negated when driving in reverse (``set_steer_heading`` reverses for turns over π/2);
* the centre is clamped to the drawing bounds, ±1000 m headless (TeamBots' GUI fenced the world
  at the visible bounds instead; tbsim never lets drawing change the physics);
* **all-or-nothing moves**: if the tentative centre is within 0.247 m of any obstacle surface the
  robot does not move; terrain under the tentative centre (last match in file order, before the
  first blocking obstacle) sets the *next* step's speed factor;
* pushables within 0.247 m of the tentative centre are pushed out to exactly 0.247 m, even when
  the move was refused; an armed gripper (trigger mode) then retries its pick-up.

The gripper (§1.6) holds at most one object at the point 0.247 m along the turret.
"""

from __future__ import annotations

from math import copysign, sqrt
from typing import TYPE_CHECKING, Any

from tbsim import jmath as jm
from tbsim.communication import Transceiver
from tbsim.forage.sensors import (
    GRIPPER_CAPTURE_RADIUS,
    RADIUS,
    VISION_FOV_DEG,
    VISION_RANGE,
    N150Sensors,
    reach_box,
)
from tbsim.geometry.units import PI, PI2, best_turn_rad, clip_heading, clip_rad
from tbsim.geometry.vec2 import Vec2
from tbsim.objects.base import CircularBody, SimulatedObject
from tbsim.objects.robot import RobotCommon

if TYPE_CHECKING:
    from tbsim.kernel.world import World

MAX_TRANSLATION = 0.508
MAX_STEER = 0.7854
MAX_TURRET = 0.7854
SONAR_RADIUS = 0.23  # declared only
GRIPPER_POSITION = 0.35  # declared, never used: the simulated gripper point is at RADIUS
HALF_PI = PI / 2
#: prefilter reach of the blocking test: RADIUS plus a slack that rounding can never exceed
_REACH = RADIUS + 1e-9
#: the headless drawing bounds the physics clamps against (left, right, bottom, top)
HEADLESS_BOUNDS = (-1000.0, 1000.0, -1000.0, 1000.0)


class SimpleN150Sim(N150Sensors, RobotCommon, CircularBody, SimulatedObject):
    """A Nomad 150 with a turret (``EDU.gatech.cc.is.abstractrobot.SimpleN150Sim``)."""

    #: reads no dictionary / --set option (see tbsim.plugins.options)
    declared_options = ()

    is_obstacle = True
    is_robot = True
    has_dynamics = True
    robot_kind = "SimpleN150"
    #: the interfaces it implements: control systems for any of them accept it
    robot_kinds: tuple[str, ...] = ("SimpleN150",)
    java_name = "EDU.gatech.cc.is.abstractrobot.SimpleN150Sim"

    RADIUS = RADIUS
    MAX_TRANSLATION = MAX_TRANSLATION
    MAX_STEER = MAX_STEER
    MAX_TURRET = MAX_TURRET
    VISION_RANGE = VISION_RANGE
    VISION_FOV_DEG = VISION_FOV_DEG
    GRIPPER_CAPTURE_RADIUS = GRIPPER_CAPTURE_RADIUS

    #: whether draw() shows the vision arc (CaptureSim's is commented out in TeamBots)
    draws_vision_arc = True
    #: whether terrain under the robot scales its speed (CaptureSim ignores terrain)
    feels_terrain = True

    def __init__(self) -> None:
        super().__init__()
        self.radius = RADIUS  # an instance field: a class attribute would hide the typed one
        self.sx, self.sy, self.st, self.sr = 1.0, 0.0, 0.0, 1.0
        self.turret = 0.0
        self.left, self.right, self.bottom, self.top = HEADLESS_BOUNDS
        self._init_state()
        self._init_sensors()
        self.transceiver = Transceiver(self)
        self.trail: list[tuple[float, float]] = []
        self.dictionary = None

    def _init_state(self) -> None:
        self.time = 0
        self.timed = 0.0
        self.desired_heading = 0.0
        self.in_reverse = False
        self.desired_turret_heading = 0.0
        self.desired_speed = 0.0
        self.base_speed = MAX_TRANSLATION
        self.last_traversability = 1.0
        self.gripper_closed = False
        self.trigger_mode = False
        self.in_gripper: Any = None
        self.display_string = "blank"
        self._vkey: Any = None
        self._vcache: Any = None

    def init(self, x, y, theta, radius, fg, bg, vision_class, id, seed):  # type: ignore[no-untyped-def]
        """The loader's ``init``: r is ignored (the body is 0.247 m), theta sets body and turret."""
        super().init(x, y, theta, RADIUS, fg, bg, vision_class, id, seed)
        self.trail = []
        self.sx, self.sy, self.st, self.sr = 1.0, 0.0, 0.0, 1.0
        self._sett_steer(theta)
        self.turret = theta  # not clipped
        self._init_state()

    def bind(self, world: "World") -> None:
        """Learn the world after loading: obstacles, terrain, pushables, kin, radio team."""
        self.world = world
        others = [o for o in world.objects if o is not self]
        obstacles = [o for o in others if o.is_obstacle]
        self._circles = [o for o in obstacles if getattr(o, "circular", False)]
        self._shapes = [(o, reach_box(o)) for o in obstacles if not getattr(o, "circular", False)]
        self._terrain = [o for o in others if not o.is_obstacle and o.is_terrain and self.feels_terrain]
        # (pushable, whether its closest point is its centre: then |x − ppx| bounds it from below)
        self._pushables = [(o, bool(getattr(o, "closest_is_center", False)))
                           for o in others if o.is_pushable]
        self._bind_sensors(world)
        team = [o for o in world.objects if o.is_robot and o.vision_class == self.vision_class]
        self.transceiver.bind_team(team, team[0].id if team else 0)

    # -- steering helpers ------------------------------------------------------------------
    def _sett_steer(self, t: float) -> None:
        """``steer.sett(t)``: normalise to [0, 2π], rebuild x, y from the (unit) length."""
        while t > PI2:
            t -= PI2
        while t < 0:
            t += PI2
        self.st = t
        r = self.sr
        self.sy = r * jm.sin(t)
        self.sx = r * jm.cos(t)

    # -- physics ---------------------------------------------------------------------------
    def step(self, dt_ms: int, world: "World") -> None:
        self.time += dt_ms
        d = dt_ms / 1000.0
        self.timed = self.timed + d
        # body, rate-limited
        st = self.st
        sturn = best_turn_rad(st, self.desired_heading)
        lim = MAX_STEER * d
        if abs(sturn) > lim:
            sturn = -lim if sturn < 0 else lim
        nt = st + sturn
        if nt != st or copysign(1.0, nt) != copysign(1.0, st) or nt > PI2 or nt < 0:
            self._sett_steer(nt)
        # turret, rate-limited
        turret = self.turret
        tturn = best_turn_rad(turret, self.desired_turret_heading)
        tlim = MAX_TURRET * d
        if abs(tturn) > tlim:
            tturn = -tlim if tturn < 0 else tlim
        self.turret = clip_rad(turret + tturn)
        # velocity (previous step's traversability) and this step's move
        speed = self.base_speed * self.last_traversability * self.desired_speed
        if self.in_reverse:
            speed = -speed
        key = (self.sx, self.sy, speed, copysign(1.0, speed), dt_ms)
        if key == self._vkey:
            vx, vy, vt, vr, mvx, mvy, mvt, mvr = self._vcache
        else:
            vx, vy, vt, vr, mvx, mvy, mvt, mvr = _velocity_and_move(self.sx, self.sy, speed, d)
            self._vkey = key
            self._vcache = (vx, vy, vt, vr, mvx, mvy, mvt, mvr)
        # drawing bounds (±1000 m headless): clamp the centre, zero that axis of velocity and move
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
        # obstacles (first blocker in file order) and terrain before it
        blocker = None
        for o in self._circles:
            r = o.radius
            lim = r + _REACH
            dx = o.x - ppx
            if dx > lim or dx < -lim:
                continue
            dy = o.y - ppy
            if dy > lim or dy < -lim:
                continue
            dist = sqrt(dx * dx + dy * dy)
            if dist < r or dist - r < RADIUS:
                blocker = o.id
                break
        for o, box in self._shapes:
            if blocker is not None and o.id > blocker:
                break
            if box is not None and (ppx < box[0] - _REACH or ppx > box[1] + _REACH
                                    or ppy < box[2] - _REACH or ppy > box[3] + _REACH):
                continue
            if o.closest_dist(ppx, ppy) < RADIUS:
                blocker = o.id
                break
        factor = 1.0
        for o in self._terrain:
            if blocker is not None and o.id > blocker:
                break
            if o.closest_dist(ppx, ppy) == 0:
                factor = o.traversability
        self.last_traversability = factor
        if blocker is None:
            self.x = x + mvx
            self.y = y + mvy
        # pushing, from the tentative point even if the move was refused
        for o, centred in self._pushables:
            if centred:
                dx = o.x - ppx
                if dx >= RADIUS or dx <= -RADIUS:
                    continue
                dy = o.y - ppy
                if dy >= RADIUS or dy <= -RADIUS:
                    continue
            if o.closest_dist(ppx, ppy) < RADIUS:
                tmp = o.closest_point(ppx, ppy)
                tmp.setr(RADIUS - tmp.r)
                o.push(tmp, Vec2.raw(vx, vy, vt, vr))
        if self.trigger_mode:
            self.set_gripper_fingers(-1, -1)

    # -- motion actuators --------------------------------------------------------------------
    def set_steer_heading(self, t: int, heading: float) -> None:
        """Turn towards ``heading``; a turn of more than π/2 drives in reverse instead."""
        desired = clip_heading(heading)
        if abs(best_turn_rad(self.st, desired)) > HALF_PI:
            self.in_reverse = True
            desired = clip_rad(desired + PI)
        else:
            self.in_reverse = False
        self.desired_heading = desired

    def reset_steer_heading(self, heading: float) -> None:
        """Set the body heading at once (the opposite one while reversing)."""
        h = clip_heading(heading)
        if self.in_reverse:
            h = clip_rad(h + PI)
        self._sett_steer(h)

    def set_turret_heading(self, t: int, heading: float) -> None:
        """Turn the turret towards ``heading`` (it never reverses)."""
        self.desired_turret_heading = clip_rad(heading)

    def reset_turret_heading(self, heading: float) -> None:
        self.turret = clip_rad(heading)

    def reset_position(self, p: Vec2) -> None:
        self.x = p.x
        self.y = p.y

    # -- gripper -------------------------------------------------------------------------------
    def set_gripper_fingers(self, t: int, g: float) -> None:
        """g ≥ 1 opens (dropping what is held), 0 closes (picking up), < 0 arms the trigger."""
        if g >= 1:
            g = 1
            self.gripper_closed = False
            self.trigger_mode = False
        if g == 0:
            self.trigger_mode = False
        if g < 0:
            g = 1
            self.trigger_mode = True
            self.gripper_closed = False
        if (g == 0 or self.trigger_mode) and not self.gripper_closed and self.in_gripper is None:
            gx, gy = self.gripper_point()
            o = self._at_gripper(gx, gy, True)
            if o is not None:
                self.in_gripper = o
                o.pick_up(self)
                self.trigger_mode = False
                self.gripper_closed = True
        elif g == 1:
            held = self.in_gripper
            if held is not None:
                gx, gy = self.gripper_point()
                held.put_down(gx, gy)
                self.in_gripper = None
            self.gripper_closed = False
            self.trigger_mode = False
        if g == 0:
            self.trigger_mode = False
            self.gripper_closed = True

    def set_gripper_height(self, t: int, h: float) -> None:
        """No effect in simulation."""

    # -- object protocol -----------------------------------------------------------------------
    def center_dist(self, fx: float, fy: float) -> float:
        dx = self.x - fx
        dy = self.y - fy
        return sqrt(dx * dx + dy * dy)

    def draw(self, canvas) -> None:  # type: ignore[no-untyped-def]
        x = self.x
        y = self.y
        canvas.circle(x, y, RADIUS, self.fg, self.fg)
        t = self.turret
        canvas.line(x, y, x + RADIUS * jm.cos(t), y + RADIUS * jm.sin(t), self.bg, 2.0)
        if self.draws_vision_arc:
            self._draw_vision_arc(canvas)
        st = self.st
        half = RADIUS / 2.0
        canvas.line(x, y, x + half * jm.cos(st), y + half * jm.sin(st), self.bg, 1.0)
        held = self.in_gripper
        if held is not None and hasattr(held, "draw_at"):
            gx, gy = self.gripper_point()
            held.draw_at(canvas, gx, gy)

    def _draw_vision_arc(self, canvas) -> None:  # type: ignore[no-untyped-def]
        """The vision arc: (int)(turret in degrees) − 50 … + 50, at the vision range."""
        x = self.x
        y = self.y
        t = self.turret
        centre = int(t * 360.0 / PI2)
        pts = []
        for k in range(centre - VISION_FOV_DEG // 2, centre + VISION_FOV_DEG // 2 + 1, 5):
            a = k * PI2 / 360.0
            pts.append((x + VISION_RANGE * jm.cos(a), y + VISION_RANGE * jm.sin(a)))
        polyline = getattr(canvas, "polyline", None)
        if polyline is not None:
            polyline(pts, self.bg, 1.0)
        else:
            for (x1, y1), (x2, y2) in zip(pts, pts[1:]):
                canvas.line(x1, y1, x2, y2, self.bg, 1.0)

    @property
    def num(self) -> int:
        """What the robot-ids view shows: the player number (§1.7)."""
        return self._player_number


class MultiForageN150Sim(SimpleN150Sim):
    """The forage robot (``EDU.gatech.cc.is.abstractrobot.MultiForageN150Sim``): a SimpleN150Sim."""

    robot_kind = "MultiForageN150"
    robot_kinds = ("MultiForageN150", "SimpleN150")
    java_name = "EDU.gatech.cc.is.abstractrobot.MultiForageN150Sim"


def _velocity_and_move(sx: float, sy: float, speed: float, d: float) -> tuple[float, ...]:
    """velocity := VEC(steer.x, steer.y).setr(speed); mvstep := VEC(velocity).setr(|v|·d)."""
    vt = jm.atan2(sy, sx)
    vy = speed * jm.sin(vt)
    vx = speed * jm.cos(vt)
    vr = speed
    if speed < 0:  # setr with a negative length flips the heading, not x, y
        vt += PI
        while vt >= PI2:
            vt -= PI2
        while vt < 0:
            vt += PI2
        vr = -speed
    mr = sqrt(vx * vx + vy * vy)
    mvt = jm.atan2(vy, vx)
    mr = mr * d
    mvy = mr * jm.sin(mvt)
    mvx = mr * jm.cos(mvt)
    return vx, vy, vt, vr, mvx, mvy, mvt, mr


def _recompute_polar(x: float, y: float, t: float) -> tuple[float, float]:
    """After ``setx``/``sety``: r = sqrt(x² + y²), and t = atan2(y, x) only if r > 0."""
    r = sqrt(x * x + y * y)
    if r > 0:
        t = jm.atan2(y, x)
    return t, r
