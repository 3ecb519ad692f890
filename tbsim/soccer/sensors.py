"""The SocSmall sensor API of ``SocSmallSim`` (spec §5.4–5.5, stock-teams §3.2).

Kept apart from the physics so each file has one job. Vectors are built exactly as the original
builds them, because teams see their bits:

* ball and goals: ``Vec2(target)`` minus ``Vec2(position)``: x, y differences, t = atan2, fresh;
* teammates / opponents: for each robot of the same / another vision class, in file order, the
  vector to its nearest *surface* point, kept when shorter than the kin range (4 m); the cache
  holds ``Vec2(d.x, d.y)``. Teammates come back as fresh copies on every call; opponents as the
  cached list itself (a caller that mutates it changes later calls' results, as in Java);
* the caches refresh when ``t > last`` or ``t == -1``; they start empty (so at t = 0 a team sees
  no teammates, opponents or obstacles, and ``get_just_scored`` is 0).
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

from tbsim import jmath as jm
from tbsim.geometry.vec2 import Vec2
from tbsim.objects.base import SimulatedObject

if TYPE_CHECKING:
    from tbsim.kernel.world import World

#: the robot body and kicker geometry (m); tbsim.soccer.robot uses these same constants
RADIUS = 0.06
KICKER_SPOT_RADIUS = 0.02


class SocSmallSensors(SimulatedObject):
    """The sensor half of :class:`tbsim.soccer.robot.SocSmallSim`: every sensor a team author calls.

    A base class rather than a mixin, so that the compiled build can make it one extension type
    with the physics (sensors.pxd): an extension type has a single compiled base.
    """

    def _init_sensors(self) -> None:
        self.kin_range = 4.0
        self.obstacle_range = 4.0
        self._mates_last = 0
        self._mates: list[Vec2] = []
        self._opps_last = 0
        self._opps: list[Vec2] = []
        self._obst_last = 0
        self._obst: list[Vec2] = []
        self._scored_last = 0
        self._scored = 0
        self._mate_robots: list = []
        self._opp_robots: list = []

    def _bind_sensors(self, world: "World", robots: list) -> None:
        vc = self.vision_class
        self._mate_robots = [r for r in robots if r is not self and r.vision_class == vc]
        self._opp_robots = [r for r in robots if r.vision_class != vc]

    # -- positions -------------------------------------------------------------------------
    def get_steer_heading(self, t: int = -1) -> float:
        """Current heading (radians); [0, 2π] normally, an atan2 value right after a goal."""
        return self.st

    def _towards(self, tx: float, ty: float) -> Vec2:
        """``Vec2(tx, ty).sub(Vec2(position))`` with one atan2 instead of three, same bits."""
        x = tx - self.x
        y = ty - self.y
        v = Vec2.__new__(Vec2)
        v.x = x
        v.y = y
        r = v.r = math.sqrt(x * x + y * y)
        v.t = jm.atan2(y, x) if r > 0.0 else jm.atan2(ty, tx)
        return v

    def get_ball(self, t: int = -1) -> Vec2:
        """Vector from this robot to the ball's centre (fresh, never cached)."""
        ball = self.ball
        if ball is None:
            return Vec2()
        return self._towards(ball.x, ball.y)

    def get_our_goal(self, t: int = -1) -> Vec2:
        """Vector to the centre of the goal this robot defends (negative x means West)."""
        return self._towards(self.our_goal_x, 0.0)

    def get_opponents_goal(self, t: int = -1) -> Vec2:
        """Vector to the centre of the goal this robot attacks."""
        return self._towards(self.goal_x, 0.0)

    # -- kin ---------------------------------------------------------------------------------
    def _surface_vectors(self, robots: list) -> list[Vec2]:
        px = self.x
        py = self.y
        rng = self.kin_range
        radius = RADIUS
        out = []
        atan2 = jm.atan2
        sin = jm.sin
        cos = jm.cos
        for o in robots:
            ox = o.x
            oy = o.y
            dx = ox - px
            dy = oy - py
            dr = math.sqrt(dx * dx + dy * dy)
            t = atan2(dy, dx) if dr > 0.0 else atan2(oy, ox)
            nr = 0.0 if dr < radius else dr - radius
            if nr < rng:
                # Vec2(nr·cos t, nr·sin t), built inline (this loop is on every team's hot path)
                cy = nr * sin(t)
                cx = nr * cos(t)
                v = Vec2.__new__(Vec2)
                v.x = cx
                v.y = cy
                v.t = atan2(cy, cx)
                v.r = math.sqrt(cx * cx + cy * cy)
                out.append(v)
        return out

    def get_teammates(self, t: int) -> list[Vec2]:
        """Vectors to the nearest surface point of each teammate in range (fresh copies)."""
        if t > self._mates_last or t == -1:
            self._mates = self._surface_vectors(self._mate_robots)
            if t != -1:
                self._mates_last = t
        # Java returns new Vec2(c.x, c.y) for each cached c: the same four fields bit for bit as
        # a verbatim copy, since c was itself built from those components.
        return _copies(self._mates)

    def get_opponents(self, t: int) -> list[Vec2]:
        """Vectors to the nearest surface point of each opponent in range (the cached list itself)."""
        if t > self._opps_last or t == -1:
            self._opps = self._surface_vectors(self._opp_robots)
            if t != -1:
                self._opps_last = t
        return self._opps

    def set_kin_max_range(self, r: float) -> None:
        """Range (m) of get_teammates / get_opponents (default 4.0)."""
        self.kin_range = r

    def get_obstacles(self, t: int) -> list[Vec2]:
        """Closest-point vectors of every obstacle in range (robots, corners; not the ball).

        As for teammates, the cache holds ``Vec2(c.x, c.y)`` of each closest point and every call
        returns fresh copies. (No stock team reads this sensor, so no reference game pins it.)
        """
        if t > self._obst_last or t == -1:
            px = self.x
            py = self.y
            rng = self.obstacle_range
            found = []
            for o in self._obstacles:
                c = o.closest_point(px, py)
                if c.r < rng:
                    found.append(Vec2(c.x, c.y))  # cached like the kin sensors: rebuilt from x, y
            self._obst = found
            if t != -1:
                self._obst_last = t
        return _copies(self._obst)

    def set_obstacle_max_range(self, r: float) -> None:
        """Range (m) of get_obstacles (default 4.0)."""
        self.obstacle_range = r

    # -- ball and referee ------------------------------------------------------------------
    def get_just_scored(self, t: int) -> int:
        """+1 right after this team scored, −1 right after it conceded, else 0 (cached)."""
        if t > self._scored_last or t == -1:
            ball = self.ball
            if ball is None:
                v = 0
            elif self.east:
                v = -1 if ball.east_kick_off() else (1 if ball.west_kick_off() else 0)
            else:
                v = -1 if ball.west_kick_off() else (1 if ball.east_kick_off() else 0)
            self._scored = v
            if t != -1:
                self._scored_last = t
        return self._scored

    def can_kick(self, t: int = -1) -> bool:
        """True if the ball centre is within 0.02 m of the point 0.06 m ahead of the robot."""
        ball = self.ball
        if ball is None:
            return False
        # k = Vec2(steer.x, steer.y).setr(RADIUS) + position; |ball − k| <= 0.02. Only lengths
        # and k's own angle are read, so the other angles are not computed.
        radius = RADIUS
        reach = KICKER_SPOT_RADIUS
        kt = jm.atan2(self.sy, self.sx)
        ky = radius * jm.sin(kt)
        kx = radius * jm.cos(kt)
        dx = ball.x - (kx + self.x)
        dy = ball.y - (ky + self.y)
        return math.sqrt(dx * dx + dy * dy) <= reach


def _copies(vectors: list[Vec2]) -> list[Vec2]:
    """Verbatim copies (``Vec2.clone``) written inline: these lists are built every step."""
    out = []
    for c in vectors:
        v = Vec2.__new__(Vec2)
        v.x = c.x
        v.y = c.y
        v.t = c.t
        v.r = c.r
        out.append(v)
    return out
