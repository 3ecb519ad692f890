"""A small stand-in for SocSmallSim: a frozen world state and the SocSmall API the teams call.

It implements the sensor contract of stock-teams §3.2 (vector construction, the cache rule that
makes teammates/opponents empty at t = 0, fresh teammate copies, the *shared* opponent list) and
records every actuator call, so team logic can be tested without the kernel's physics. Positions
do not move: a step of the fake world only advances time.
"""

from __future__ import annotations

from math import sqrt

from tbsim import jmath as jm
from tbsim.geometry.units import clip_rad
from tbsim.geometry.vec2 import Vec2
from tbsim.soccer.robot import SocSmallSim

RADIUS = 0.06
GOAL_X = 1.37

#: Start spots of the stock layout (stock-teams §10.1): West at kick-off, East at receive spots.
WEST_SPOTS = {1: (-0.5, 0.0), 2: (-0.15, 0.5), 3: (-0.15, 0.0), 4: (-0.15, -0.5), 0: (-1.2, 0.0)}
EAST_SPOTS = {1: (0.5, 0.25), 2: (0.15, 0.5), 3: (0.5, -0.25), 4: (0.15, -0.5), 0: (1.2, 0.0)}


class FakeWorld:
    """Robots and a ball at given places; ``robots`` in id order."""

    def __init__(self, ball: tuple[float, float] = (0.0, 0.0)) -> None:
        self.ball_x, self.ball_y = ball
        self.robots: list[FakeRobot] = []
        self.kicks: list[int] = []  # ids of robots that kicked, in order

    def add(self, rid: int, x: float, y: float, east: bool, heading: float | None = None,
            vision: int | None = None) -> "FakeRobot":
        robot = FakeRobot(self, rid, x, y, east, heading, vision)
        self.robots.append(robot)
        return robot

    def advance(self, dt_ms: int = 50) -> None:
        for r in self.robots:
            r.time += dt_ms


def stock_world(ball: tuple[float, float] = (0.0, 0.0)) -> FakeWorld:
    """The stock layout at step 0: ids 6–10 West, 11–15 East, facing the opponents' goal.

    The heading is the load-time one: sett(atan2 toward their goal), i.e. normalised to [0, 2π].
    """
    world = FakeWorld(ball)
    for rid in range(6, 16):
        east = rid >= 11
        x, y = (EAST_SPOTS if east else WEST_SPOTS)[rid % 5]
        gx = -GOAL_X if east else GOAL_X
        t = jm.atan2(0.0 - y, gx - x)
        while t > 2.0 * 3.141592653589793:
            t -= 2.0 * 3.141592653589793
        while t < 0:
            t += 2.0 * 3.141592653589793
        world.add(rid, x, y, east, t)
    return world


class FakeRobot(SocSmallSim):
    """The SocSmall API over a FakeWorld; every sensor and actuator call is recorded in ``calls``.

    A SocSmallSim subclass that overrides every method the teams call: the compiled stock teams
    type their robot as the compiled SocSmall robot (and call these overrides through it).
    """

    RADIUS = RADIUS
    MAX_TRANSLATION = 0.3
    KICKER_SPOT_RADIUS = 0.02

    def __init__(self, world: FakeWorld, rid: int, x: float, y: float, east: bool,
                 heading: float | None, vision: int | None) -> None:
        self.world = world
        self.id = rid
        self.x = x
        self.y = y
        self.east = east
        self.vision = vision if vision is not None else (2 if east else 1)
        self.goal_x = -GOAL_X if east else GOAL_X
        self.our_goal_x = GOAL_X if east else -GOAL_X
        self.steer = heading if heading is not None else 0.0
        self.time = 0
        self.player_number: int | None = None
        self.heading: float | None = None
        self.speed: float | None = None
        self.display = "blank"
        self.kicks = 0
        self.calls: list[str] = []
        self._mates_last = self._opps_last = self._scored_last = 0
        self._mates: list[Vec2] = []
        self._opps: list[Vec2] = []
        self.just_scored = 0
        self._scored = 0
        self.obstacle_range = 4.0

    # -- sensors --------------------------------------------------------------------------------
    def get_time(self) -> int:
        return self.time

    def get_position(self, t: int = -1) -> Vec2:
        self.calls.append("POSITION")
        return Vec2(self.x, self.y)

    def get_ball(self, t: int = -1) -> Vec2:
        self.calls.append("BALL")
        v = Vec2(self.world.ball_x, self.world.ball_y)
        v.sub(Vec2(self.x, self.y))
        return v

    def _goal(self, gx: float) -> Vec2:
        v = Vec2(gx, 0.0)
        v.sub(Vec2(self.x, self.y))
        return v

    def get_our_goal(self, t: int = -1) -> Vec2:
        self.calls.append("OURGOAL")
        return self._goal(self.our_goal_x)

    def get_opponents_goal(self, t: int = -1) -> Vec2:
        self.calls.append("THEIRGOAL")
        return self._goal(self.goal_x)

    def _surface(self, same_team: bool) -> list[Vec2]:
        out = []
        for o in self.world.robots:
            if o is self or (o.vision == self.vision) != same_team:
                continue
            d = Vec2(o.x, o.y)
            d.sub(Vec2(self.x, self.y))
            d.setr(0 if d.r < RADIUS else d.r - RADIUS)
            if d.r < 4.0:
                out.append(Vec2(d.x, d.y))
        return out

    def get_teammates(self, t: int) -> list[Vec2]:
        self.calls.append("TEAMMATES")
        if t > self._mates_last or t == -1:
            self._mates = self._surface(True)
            if t != -1:
                self._mates_last = t
        return [Vec2(c.x, c.y) for c in self._mates]

    def get_opponents(self, t: int) -> list[Vec2]:
        self.calls.append("OPPONENTS")
        if t > self._opps_last or t == -1:
            self._opps = self._surface(False)
            if t != -1:
                self._opps_last = t
        return self._opps

    def get_player_number(self, t: int = -1) -> int:
        if self.player_number is not None:
            return self.player_number
        team = sum(1 for o in self.world.robots if o.vision == self.vision)
        return self.id % team

    def get_just_scored(self, t: int) -> int:
        if t > self._scored_last or t == -1:
            self._scored = self.just_scored
            if t != -1:
                self._scored_last = t
        return self._scored

    def get_steer_heading(self, t: int = -1) -> float:
        self.calls.append("STEERHEADING")
        return self.steer

    def can_kick(self, t: int = -1) -> bool:
        self.calls.append("CANKICK")
        s = Vec2(jm.cos(self.steer), jm.sin(self.steer))
        k = Vec2(s.x, s.y)
        k.setr(RADIUS)
        k.add(Vec2(self.x, self.y))
        tmp = Vec2(self.world.ball_x, self.world.ball_y)
        tmp.sub(k)
        return tmp.r <= 0.02

    # -- actuators ------------------------------------------------------------------------------
    def set_steer_heading(self, t: int, h: float) -> None:
        self.calls.append("STEER")
        self.heading = clip_rad(h)

    def set_speed(self, t: int, s: float) -> None:
        self.calls.append("SPEED")
        self.speed = 1.0 if s > 1.0 else (0.0 if s < 0 else s)

    def kick(self, t: int) -> None:
        self.calls.append("KICK")
        self.kicks += 1
        self.world.kicks.append(self.id)
        self.world.ball_x = self.world.ball_x + 0.0
        self.world.ball_y = self.world.ball_y + 0.0

    def set_display_string(self, s: str) -> None:
        self.display = s

    def set_obstacle_max_range(self, r: float) -> None:
        self.obstacle_range = r

    def set_kin_max_range(self, r: float) -> None:
        pass


def surface_distance(a: FakeRobot, b: FakeRobot) -> float:
    """Centre distance − radius (for building test layouts)."""
    return sqrt((a.x - b.x) ** 2 + (a.y - b.y) ** 2) - RADIUS
