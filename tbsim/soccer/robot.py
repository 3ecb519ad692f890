"""The SoccerBots robot ``SocSmallSim``: its physics step and the SocSmall sensor/actuator API.

Physics (spec §5.6, fidelity checklist 4–5, 9–10): a rate-limited turn (2π rad/s), an *instant*
speed along the new heading, per-axis wall zeroing against x = ±1.37 and y = ±0.7625, the whole
move rejected within 0.06 of any obstacle's surface, a ball push computed from the *tentative*
position, and a teleport to the kick-off / receive spot after a goal. The dsc x gives only the side;
y, theta and the seed are ignored; the spot depends on ``id % 5``.

Sensors (spec §5.4–5.5, stock-teams §3): egocentric vectors in global axes, caches refreshed when
``t > last`` or ``t == -1`` (so they are empty at t = 0), the vectors built in the original's order
so that teams see the same bits. The steering and velocity vectors are kept as floats with Vec2
semantics inlined; results whose bits are already known are not recomputed.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

from tbsim import jmath as jm
from tbsim.communication import Transceiver
from tbsim.geometry.units import PI, PI2, clip_heading
from tbsim.geometry.vec2 import Vec2, vector
from tbsim.objects.base import CircularBody
from tbsim.objects.robot import RobotCommon, clip_speed
from tbsim.soccer.ball import PLAY
from tbsim.soccer.field import FIELD_X, FIELD_Y, GOAL_X
from tbsim.soccer.sensors import KICKER_SPOT_RADIUS, RADIUS, SocSmallSensors

if TYPE_CHECKING:
    from tbsim.kernel.world import World

MAX_TRANSLATION = 0.30
MAX_STEER = PI2
KICKER_SPEED = 0.50

#: East coordinates of the spots by ``id % 5``; West robots use them with x negated (§5.3).
KICKOFF_SPOTS = ((1.2, 0.0), (0.5, 0.0), (0.15, 0.5), (0.15, 0.0), (0.15, -0.5))
RECEIVE_SPOTS = ((1.2, 0.0), (0.5, 0.25), (0.15, 0.5), (0.50, -0.25), (0.15, -0.5))


def _zero_move_changes_bits(x: float, mvx: float, y: float, mvy: float) -> bool:
    """True if adding a zero move (signed zeros) would still change the position's bits (-0.0 + 0.0)."""
    return (x == 0.0 and math.copysign(1.0, x) != math.copysign(1.0, x + mvx)) or (
        y == 0.0 and math.copysign(1.0, y) != math.copysign(1.0, y + mvy)
    )


class SocSmallBody(SocSmallSensors):
    """The physics and actuators of :class:`SocSmallSim`, on top of its sensors.

    Separate from the class that adds the mixins because the compiled build makes it an extension
    type (robot.pxd), and an extension type cannot have Python mixins as bases.
    """

    def init(self, x, y, theta, radius, fg, bg, vision_class, id, seed):  # type: ignore[no-untyped-def]
        super().init(x, y, theta, RADIUS, fg, bg, vision_class, id, seed)
        self.east = not (x < 0)
        self.num = id % 5
        self.goal_x = -GOAL_X if self.east else GOAL_X  # the goal it attacks
        self.our_goal_x = GOAL_X if self.east else -GOAL_X
        sx, sy = (KICKOFF_SPOTS if not self.east else RECEIVE_SPOTS)[self.num]
        self.x = -sx if not self.east else sx
        self.y = sy
        self._aim_steer_at_goal()
        self.desired_heading = 0.0
        self.desired_speed = 0.0
        self.base_speed = MAX_TRANSLATION
        self.vx = self.vy = self.vt = self.vr = 0.0
        self.time = 0
        self.ball = None
        self.display_string = "blank"
        self.dictionary = None
        self.transceiver = Transceiver(self)
        self.trail: list[tuple[float, float]] = []
        self._init_sensors()
        # cache of the velocity/move rebuilt from (steer, speed, dt): see step()
        self._vkey_version = -1
        self._vkey_speed = 0.0
        self._vkey_dt = -1
        self._steer_synced = False

    def _aim_steer_at_goal(self) -> None:
        """steer = Vec2(goal) − position: x = gx − px, y = 0.0 − py, t = atan2, r = sqrt."""
        sx = self.goal_x - self.x
        sy = 0.0 - self.y
        self.sx = sx
        self.sy = sy
        self.sr = math.sqrt(sx * sx + sy * sy)
        self.st = jm.atan2(sy, sx)
        self._steer_version = getattr(self, "_steer_version", 0) + 1

    def _sett_steer(self, t: float) -> None:
        """Vec2.sett on the steering vector."""
        while t > PI2:
            t -= PI2
        while t < 0.0:
            t += PI2
        self.st = t
        r = self.sr
        self.sy = r * jm.sin(t)
        self.sx = r * jm.cos(t)
        self._steer_version += 1

    def bind(self, world: "World") -> None:
        """Learn the world after loading: the ball, obstacles, pushables, teammates."""
        self.world = world
        self._obstacles = [o for o in world.objects if o.is_obstacle and o is not self]
        self._circles = [o for o in self._obstacles if getattr(o, "circular", False)]
        self._others = [o for o in self._obstacles if not getattr(o, "circular", False)]
        #: (pushable, its ``centre_closest`` flag read once), as the forage robot keeps them
        self._pushables = [(o, bool(getattr(o, "centre_closest", False))) for o in world.objects
                           if o.is_pushable and o is not self]
        robots = [o for o in world.objects if o.is_robot]
        team = [r for r in robots if r.vision_class == self.vision_class]
        self._player_number = self.id % len(team) if team else 0
        self.transceiver.bind_team(team, team[0].id if team else 0)
        self._bind_sensors(world, robots)

    # -- physics ---------------------------------------------------------------------------
    def step(self, dt_ms: int, world: "World") -> None:
        ball = self.ball
        if ball is None:
            ball = self.ball = world.ball
            if ball is None:
                from tbsim.errors import TbsimError

                raise TbsimError(
                    "SocSmallSim: there is no GolfBallSim object (vision class 3) in the description"
                )
        self.time += dt_ms
        dt = dt_ms / 1000.0
        # the constants as locals (typed doubles in the compiled build: robot.pxd)
        pi = PI
        pi2 = PI2
        max_steer = MAX_STEER
        radius = RADIUS
        field_x = FIELD_X
        field_y = FIELD_Y
        # Turn, rate-limited: Units.BestTurnRad written out (it is on every robot's step).
        st = self.st
        start = st
        while start >= pi2:
            start -= pi2
        while start < 0.0:
            start += pi2
        finish = self.desired_heading
        while finish >= pi2:
            finish -= pi2
        while finish < 0.0:
            finish += pi2
        sturn = finish - start
        if sturn > pi:
            sturn -= pi2
        elif sturn < -pi:
            sturn += pi2
        lim = max_steer * dt
        if sturn > lim:
            sturn = lim
        elif sturn < -lim:
            sturn = -lim
        nt = st + sturn
        if nt != st or nt > pi2 or nt < 0.0 or not self._steer_synced:
            self._sett_steer(nt)
            self._steer_synced = True
        # Velocity = Vec2(steer.x, steer.y).setr(base · desired); mv = Vec2(v).setr(|v|·dt).
        s = self.base_speed * self.desired_speed
        if (
            self._steer_version == self._vkey_version
            and s == self._vkey_speed
            and dt_ms == self._vkey_dt
            and (s != 0.0 or math.copysign(1.0, s) == math.copysign(1.0, self._vkey_speed))  # -0.0 apart
        ):
            vx = self._cvx
            vy = self._cvy
            vt = self._cvt
            vr = self._cvr
            mvx = self._cmvx
            mvy = self._cmvy
        else:
            vt = jm.atan2(self.sy, self.sx)
            vr = s
            vy = s * jm.sin(vt)
            vx = s * jm.cos(vt)
            if vx == 0.0 and vy == 0.0:
                mvx = vx
                mvy = vy
            else:
                mt = jm.atan2(vy, vx)
                mr = math.sqrt(vx * vx + vy * vy) * dt
                mvy = mr * jm.sin(mt)
                mvx = mr * jm.cos(mt)
            self._vkey_version = self._steer_version
            self._vkey_speed = s
            self._vkey_dt = dt_ms
            self._cvx = vx
            self._cvy = vy
            self._cvt = vt
            self._cvr = vr
            self._cmvx = mvx
            self._cmvy = mvy
        # Walls, per axis: zero that component of both the velocity and the move.
        x = self.x
        y = self.y
        ppx = x + mvx
        ppy = y + mvy
        if ppx + radius > field_x or ppx - radius < -field_x:
            vx = 0.0
            vr = math.sqrt(vy * vy)
            if vr > 0.0:
                vt = jm.atan2(vy, 0.0)
            mvx = 0.0
            ppx = x
        if ppy + radius > field_y or ppy - radius < -field_y:
            vy = 0.0
            vr = math.sqrt(vx * vx)
            if vr > 0.0:
                vt = jm.atan2(0.0, vx)
            mvy = 0.0
            ppy = y
        self.vx = vx
        self.vy = vy
        self.vt = vt
        self.vr = vr
        ppx = x + mvx
        ppy = y + mvy
        # Obstacles: reject the whole move if it ends within RADIUS of any obstacle's surface.
        if mvx != 0.0 or mvy != 0.0 or _zero_move_changes_bits(x, mvx, y, mvy):
            ok = True
            for o in self._circles:
                dx = o.x - ppx
                dy = o.y - ppy
                d = math.sqrt(dx * dx + dy * dy)
                r = o.radius
                if d < r or d - r < radius:
                    ok = False
                    break
            if ok:
                for o in self._others:
                    if o.closest_dist(ppx, ppy) < radius:
                        ok = False
                        break
            if ok:
                self.x = ppx
                self.y = ppy
        # Push what is in reach of the tentative position (for the ball: its centre).
        for o, centre_closest in self._pushables:
            if centre_closest:  # the ball: closest point is its centre (inlined)
                dx = o.x - ppx
                dy = o.y - ppy
                if not math.sqrt(dx * dx + dy * dy) < radius:
                    continue
            elif not o.closest_dist(ppx, ppy) < radius:
                continue
            c = o.closest_point(ppx, ppy)
            c.setr(radius - c.r)
            v = Vec2.raw(vx, vy, vt, vr)
            v.sett(c.t)
            o.push(c, v)
        # After a goal: teleport to the kick-off or receive spot, steer at the opponents' goal.
        if ball.state != PLAY:  # ball.play_ball(), inlined
            self.trail.clear()
            kick_off = ball.east_kick_off() if self.east else ball.west_kick_off()
            sx, sy = (KICKOFF_SPOTS if kick_off else RECEIVE_SPOTS)[self.num]
            self.x = sx if self.east else -sx
            self.y = sy
            self._aim_steer_at_goal()
            self._steer_synced = False

    # -- RobotCommon's accessors that teams call every step, over this type's C fields ----------
    # SocSmallSim takes these in place of the mixin's (same behaviour, no attribute lookups).
    def get_time(self) -> int:
        """Milliseconds of simulated time since this robot was created (0 in the first step)."""
        return self.time  # type: ignore[no-any-return]

    def get_position(self, t: int = -1) -> Vec2:
        """Absolute position (a new vector)."""
        return vector(self.x, self.y)

    def set_display_string(self, s: str) -> None:
        """Text shown next to the robot when view_robot_state is on."""
        self.display_string = s

    def set_speed(self, t: int, speed: float) -> None:
        """Speed as a fraction of the base speed, clipped to [0, 1] (no reverse); NaN refused."""
        self.desired_speed = clip_speed(speed)

    # -- actuators -------------------------------------------------------------------------
    def set_steer_heading(self, t: int, heading: float) -> None:
        """Turn towards ``heading`` (radians, global) at most MAX_STEER rad/s."""
        self.desired_heading = clip_heading(heading)

    def reset_steer_heading(self, heading: float) -> None:
        """Set the heading at once (no rate limit)."""
        self._sett_steer(clip_heading(heading))
        self._steer_synced = True

    def kick(self, t: int) -> None:
        """Kick the ball at 0.5 m/s along the heading. Like TeamBots, this does NOT check can_kick."""
        st = self.st
        v = Vec2(KICKER_SPEED * jm.cos(st), KICKER_SPEED * jm.sin(st))
        self.ball.push(Vec2(0.0, 0.0), v)

    def reset_position(self, p: Vec2) -> None:
        """[quirk] sets x to p.x and then x again to p.y; y never changes."""
        self.x = p.x
        self.x = p.y

    # -- drawing ---------------------------------------------------------------------------
    def draw(self, canvas) -> None:  # type: ignore[no-untyped-def]
        """TeamBots' look: a disc in quarters, the quarter starting at the heading and its opposite
        in the first colour, the other two in the second, and a black line along the heading.
        Each quarter is a fan of six segments; the rim's 24 points are computed once."""
        from math import cos, sin, pi

        x, y, st = self.x, self.y, self.st
        centre = (x, y)
        rim = [(x + RADIUS * cos(a), y + RADIUS * sin(a))
               for a in [st + j * (pi / 12.0) for j in range(25)]]
        fg, bg = self.fg, self.bg
        polygon = canvas.polygon
        for k in range(4):
            polygon([centre, *rim[6 * k:6 * k + 7]], fg if k % 2 == 0 else bg, None)
        canvas.line(x, y, x + RADIUS * cos(st), y + RADIUS * sin(st), 0x000000, 1.0)


class SocSmallSim(RobotCommon, CircularBody, SocSmallBody):
    """A RoboCup small-size soccer robot (``EDU.gatech.cc.is.abstractrobot.SocSmallSim``).

    The mixins come first, so that their methods and flags (``circular``, ``closest_point``,
    ``get_position``, ``state_text``...) win over SimulatedObject's defaults in both builds.
    """

    #: reads no dictionary / --set option (see tbsim.plugins.options)
    declared_options = ()

    # SocSmallBody's accessors over C fields win over RobotCommon's generic ones (taken from the
    # class dict: compiled, they are C methods, which a class body cannot name directly)
    get_time = SocSmallBody.__dict__["get_time"]
    get_position = SocSmallBody.__dict__["get_position"]
    set_display_string = SocSmallBody.__dict__["set_display_string"]
    set_speed = SocSmallBody.__dict__["set_speed"]

    is_obstacle = True
    is_robot = True
    has_dynamics = True
    robot_kind = "SocSmall"
    java_name = "EDU.gatech.cc.is.abstractrobot.SocSmallSim"

    RADIUS = RADIUS
    MAX_TRANSLATION = MAX_TRANSLATION
    MAX_STEER = MAX_STEER
    KICKER_SPEED = KICKER_SPEED
    KICKER_SPOT_RADIUS = KICKER_SPOT_RADIUS

