"""Adapters between the SocSmall sensors and the learning agents: observations and action sets.

Each adapter turns what a robot's sensors report (egocentric vectors in field axes) into the
paper's four state variables, clipped to the tile coder's ranges (spec ``learning.md`` §1.3,
§1.4, §6.3), and owns the action set in physical units. Angles use :mod:`tbsim.jmath`, so exact
mode stays reproducible across platforms.

The same variables *before clipping* (spec §6.3: "the raw values go in ``info``") come from
:func:`shooting_state` / :func:`interception_state` and the adapters' ``raw_state`` methods;
clipping them with :meth:`StateSpace.clip` gives the observation bit for bit (wrapped angles are
already in [−π, π) and are never clipped).

Shooting (all from the ball, field frame, angles from the attacking direction):

====  =======================  =====  =======================
#     variable                 tiles  range
====  =======================  =====  =======================
1     distance ball → goal     8      [0, 1.5] m
2     distance ball → goalie   8      [0, 1.5] m
3     angle ball → goal        10     [−π/2, π/2]
4     angle ball → goalie      10     [−π/2, π/2]
====  =======================  =====  =======================

Actions: 19 kick directions, offsets (−27 + 3k)° from the direction ball → goal centre.

Interception:

====  =======================  =====  ===========================================
#     variable                 tiles  range
====  =======================  =====  ===========================================
1     distance ball → player   8      [0, 3.2] m
2     angle ball → player      8      [−π, π), wrapped
3     ball speed               10     [0, 0.6] m/s (one-step difference)
4     ball heading             10     [−π, π), wrapped (last heading kept at rest)
====  =======================  =====  ===========================================

Actions: 11 headings, bearing(player → ball) + (−75 + 15k)°, at full speed.
"""

from __future__ import annotations

from dataclasses import dataclass
from math import pi, radians, sqrt

from tbsim import jmath as jm
from tbsim.errors import TbsimError
from tbsim.learning import GridTileCoder
from tbsim.soccer.sensors import RADIUS

__all__ = [
    "StateSpace",
    "SHOOTING_SPACE",
    "INTERCEPTION_SPACE",
    "SHOOTING_ACTIONS_DEG",
    "INTERCEPTION_ACTIONS_DEG",
    "ShootingAdapter",
    "InterceptionAdapter",
    "shooting_observation",
    "shooting_state",
    "interception_observation",
    "interception_state",
    "wrap_pi",
    "goalie_centre",
]

PI2 = 2.0 * pi


@dataclass(frozen=True)
class StateSpace:
    """The tile-coded state: names, bounds, tiles per dimension and wrap flags."""

    names: tuple[str, ...]
    lows: tuple[float, ...]
    highs: tuple[float, ...]
    tiles: tuple[int, ...]
    wrap: tuple[bool, ...]

    def coder(self, tilings: int, offsets: str, seed: int) -> GridTileCoder:
        return GridTileCoder(self.lows, self.highs, self.tiles, tilings, wrap=self.wrap,
                             offsets=offsets, seed=seed)

    def clip(self, values: list[float]) -> list[float]:
        """Raw state variables clipped to the bounds, as observations are (wrapped dimensions
        pass unchanged: their values are already wrapped into range)."""
        return [v if w else _clip(v, lo, hi)
                for v, lo, hi, w in zip(values, self.lows, self.highs, self.wrap)]


SHOOTING_SPACE = StateSpace(
    ("distance_ball_goal", "distance_ball_goalie", "angle_ball_goal", "angle_ball_goalie"),
    (0.0, 0.0, -pi / 2, -pi / 2),
    (1.5, 1.5, pi / 2, pi / 2),
    (8, 8, 10, 10),
    (False, False, False, False),
)

INTERCEPTION_SPACE = StateSpace(
    ("distance_ball_player", "angle_ball_player", "ball_speed", "ball_heading"),
    (0.0, -pi, 0.0, -pi),
    (3.2, pi, 0.6, pi),
    (8, 8, 10, 10),
    (False, True, False, True),
)

SHOOTING_ACTIONS_DEG = tuple(float(-27 + 3 * k) for k in range(19))
INTERCEPTION_ACTIONS_DEG = tuple(float(-75 + 15 * k) for k in range(11))


def wrap_pi(a: float) -> float:
    """An angle in [−π, π)."""
    while a >= pi:
        a -= PI2
    while a < -pi:
        a += PI2
    return a


def _clip(v: float, lo: float, hi: float) -> float:
    return lo if v < lo else hi if v > hi else v


def shooting_state(ball_goal: tuple[float, float], ball_goalie: tuple[float, float],
                   sign: float) -> list[float]:
    """The four shooting variables, unclipped (distances in m, angles in (−π, π]), from the
    vectors ball → goal centre and ball → goalie centre (field axes); ``sign`` is +1 when
    attacking the East goal (angles are measured from there)."""
    gx, gy = ball_goal
    kx, ky = ball_goalie
    return [
        sqrt(gx * gx + gy * gy),
        sqrt(kx * kx + ky * ky),
        jm.atan2(sign * gy, sign * gx),
        jm.atan2(sign * ky, sign * kx),
    ]


def shooting_observation(ball_goal: tuple[float, float], ball_goalie: tuple[float, float],
                         sign: float) -> list[float]:
    """The four shooting variables (:func:`shooting_state`) clipped to the tile coder's ranges."""
    d_goal, d_goalie, a_goal, a_goalie = shooting_state(ball_goal, ball_goalie, sign)
    half = pi / 2
    return [
        _clip(d_goal, 0.0, 1.5),
        _clip(d_goalie, 0.0, 1.5),
        _clip(a_goal, -half, half),
        _clip(a_goalie, -half, half),
    ]


def interception_state(ball_player: tuple[float, float], ball_motion: tuple[float, float],
                       dt: float, last_heading: float) -> tuple[list[float], float]:
    """The four interception variables, unclipped (distance in m, speed in m/s, angles wrapped
    into [−π, π)), from the vector ball → player and the ball's displacement over the last step
    (``dt`` seconds); returns them and the heading to keep for a ball at rest."""
    px, py = ball_player
    mx, my = ball_motion
    moved = sqrt(mx * mx + my * my)
    heading = wrap_pi(jm.atan2(my, mx)) if moved > 0.0 else last_heading
    return [sqrt(px * px + py * py), wrap_pi(jm.atan2(py, px)), moved / dt, heading], heading


def interception_observation(ball_player: tuple[float, float], ball_motion: tuple[float, float],
                             dt: float, last_heading: float) -> tuple[list[float], float]:
    """The four interception variables (:func:`interception_state`) clipped to the tile coder's
    ranges; returns them and the heading to keep for a ball at rest."""
    (dist, angle, speed, heading), kept = interception_state(ball_player, ball_motion, dt,
                                                             last_heading)
    return [_clip(dist, 0.0, 3.2), angle, _clip(speed, 0.0, 0.6), heading], kept


def goalie_centre(robot, goal: tuple[float, float], t: int = -1) -> tuple[float, float] | None:  # type: ignore[no-untyped-def]
    """Robot → centre of the opponent nearest the goal at ``goal`` (robot → goal), from the
    ``get_opponents`` sensor (nearest surface points, moved out by the body radius along the
    same bearing); None when no opponent is in sensor range."""
    best = None
    best_d = 0.0
    gx, gy = goal
    for v in robot.get_opponents(t):
        reach = v.r + RADIUS
        cx = reach * jm.cos(v.t)
        cy = reach * jm.sin(v.t)
        d = (cx - gx) * (cx - gx) + (cy - gy) * (cy - gy)
        if best is None or d < best_d:
            best = (cx, cy)
            best_d = d
    return best


class ShootingAdapter:
    """Observations of the shooter's robot, through its own SocSmall sensors.

    Everything is egocentric, as a player in a match sees it: ``get_ball()`` (robot → ball),
    ``get_opponents_goal()`` (robot → the attacked goal's centre) and ``get_opponents()`` (robot →
    each opponent's nearest surface point). The goalie is the opponent nearest the attacked goal,
    taken at its centre (:func:`goalie_centre`); with no opponent in range the goalie is taken to
    stand at the goal centre. The attacked side comes from the same sensors (position + goal
    vector), so the adapter works unchanged in the drill and in a match, on either side.
    """

    space = SHOOTING_SPACE
    actions_deg = SHOOTING_ACTIONS_DEG

    def __init__(self, robot, require_goalie: bool = True) -> None:  # type: ignore[no-untyped-def]
        self.robot = robot
        self.offsets_rad = [radians(d) for d in self.actions_deg]
        if require_goalie and not robot.get_opponents(-1):
            raise TbsimError("the learning shooter has no goalie: no robot of the other team")

    @property
    def sign(self) -> float:
        """+1 when the robot attacks the East goal (angles are measured from there)."""
        r = self.robot
        return 1.0 if r.get_position(-1).x + r.get_opponents_goal(-1).x > 0 else -1.0

    def vectors(self) -> tuple[tuple[float, float], tuple[float, float], tuple[float, float]]:
        """(robot → ball, ball → goal centre, ball → goalie centre), field axes, from sensors."""
        r = self.robot
        b = r.get_ball(-1)
        g = r.get_opponents_goal(-1)
        bx = b.x
        by = b.y
        goal = (g.x, g.y)
        k = goalie_centre(r, goal)
        kx, ky = goal if k is None else k
        return (bx, by), (g.x - bx, g.y - by), (kx - bx, ky - by)

    def observe(self) -> tuple[list[float], float]:
        """The observation and the bearing ball → goal centre (field frame, radians)."""
        _, bg, bk = self.vectors()
        return shooting_observation(bg, bk, self.sign), jm.atan2(bg[1], bg[0])

    def raw_state(self) -> list[float]:
        """The state variables before clipping (diagnostics; reads sensors, changes nothing)."""
        _, bg, bk = self.vectors()
        return shooting_state(bg, bk, self.sign)


class InterceptionAdapter:
    """Observations of the interceptor's robot, through its own sensors; keeps the one-step
    history of the ball's position.

    The ball's position is what the robot perceives: ``get_position()`` + ``get_ball()``; its
    motion is the one-step difference of that, the vector ball → player is ``−get_ball()``.
    """

    space = INTERCEPTION_SPACE
    actions_deg = INTERCEPTION_ACTIONS_DEG

    def __init__(self, robot) -> None:  # type: ignore[no-untyped-def]
        self.robot = robot
        self.offsets_rad = [radians(d) for d in self.actions_deg]
        self.reset()

    def reset(self) -> None:
        """New episode: no position history, heading 0."""
        self._prev: tuple[float, float] | None = None
        self._heading = 0.0

    def _sense(self) -> tuple[float, float, float, float]:
        """(robot → ball x, y; perceived ball position x, y)."""
        r = self.robot
        p = r.get_position(-1)
        b = r.get_ball(-1)
        return b.x, b.y, p.x + b.x, p.y + b.y

    def remember(self) -> None:
        """Record the ball position (the warm-up step before an episode's first observation)."""
        _, _, bx, by = self._sense()
        self._prev = (bx, by)

    def observe(self, dt: float, advance: bool = True) -> tuple[list[float], float]:
        """The observation and the bearing player → ball; ``advance`` moves the history on."""
        rbx, rby, bx, by = self._sense()
        prev = self._prev if self._prev is not None else (bx, by)
        obs, heading = interception_observation((-rbx, -rby), (bx - prev[0], by - prev[1]), dt,
                                                self._heading)
        if advance:
            self._prev = (bx, by)
            self._heading = heading
        return obs, jm.atan2(rby, rbx)

    def raw_state(self, dt: float) -> list[float]:
        """The state variables before clipping, from the same history as the next
        :meth:`observe` (diagnostics; pure: the history does not move)."""
        rbx, rby, bx, by = self._sense()
        prev = self._prev if self._prev is not None else (bx, by)
        return interception_state((-rbx, -rby), (bx - prev[0], by - prev[1]), dt,
                                  self._heading)[0]
