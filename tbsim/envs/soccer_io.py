"""Per-robot observations from the SocSmall sensors, and the soccer action sets, for the general
environments (:mod:`tbsim.envs.robot`, :mod:`tbsim.envs.team`).

Observation of one robot — what its own sensors report (``get_ball``, ``get_opponents_goal``,
``get_our_goal``, ``get_teammates``, ``get_opponents``, ``can_kick``, its position and steering
heading), plus the ball's velocity from the one-step difference of ``get_ball`` + position (the
interception adapter's finite difference). Vectors are egocentric offsets in field axes, as the
sensors give them. With ``mirror`` (the default) an East robot's vectors are turned by 180°, so
every robot sees the goal it attacks towards +x and one policy can play either side.

==========  ========================================================  ==========
slots       value                                                     bounds
==========  ========================================================  ==========
0, 1        position x, y (m)                                         ±1.5, ±0.9
2, 3        cos, sin of the steering heading                          ±1
4, 5        ball vector (m)                                           ±3.0, ±1.8
6, 7        ball velocity (m/s)                                       ±1.0
8, 9        opponents' goal vector (m)                                ±3.0, ±1.8
10, 11      own goal vector (m)                                       ±3.0, ±1.8
12          can_kick (0 or 1)                                         [0, 1]
13 …        teammates' nearest-point vectors, file order, 2 each      ±3.0, ±1.8
…           opponents' nearest-point vectors, file order, 2 each      ±3.0, ±1.8
==========  ========================================================  ==========

Robots out of sensor range (4 m: never on the SoccerBots field) leave zeros. Values are clipped
to the bounds.

Actions (heading in the same attack frame as the observation):

* discrete, :data:`SOCCER_ACTIONS`: 0 stop; 1–8 drive at full speed towards 0°, 45°, …, 315°
  (0° = towards the opponents' goal end); 9 drive at the ball; 10 turn to the opponents' goal
  and kick when the ball is in the kicker;
* continuous, ``Box([-1, 0, -1], [1, 1, 1])``: heading × π, speed (fraction of 0.3 m/s), kick
  when > 0 (and ``can_kick()``).
"""

from __future__ import annotations

from math import pi
from typing import Any

import numpy as np
from gymnasium import spaces

from tbsim import jmath as jm
from tbsim.envs.external import Command

__all__ = [
    "SOCCER_ACTIONS",
    "SoccerObserver",
    "continuous_action_space",
    "decode_continuous",
    "decode_discrete",
    "discrete_action_space",
]

SOCCER_ACTIONS = ("stop",) + tuple(f"move_{45 * k}" for k in range(8)) + ("chase_ball", "kick")
_VEC = (3.0, 1.8)


class SoccerObserver:
    """Builds one robot's observation vector."""

    def __init__(self, robot: Any, mirror: bool = True) -> None:
        self.robot = robot
        self.flip = -1.0 if (mirror and robot.east) else 1.0
        mates = [r for r in robot.world.robots if r is not robot
                 and r.vision_class == robot.vision_class]
        opps = [r for r in robot.world.robots if r.vision_class != robot.vision_class]
        self.n_mates = len(mates)
        self.n_opps = len(opps)
        names = ["x", "y", "heading_cos", "heading_sin", "ball_x", "ball_y", "ball_vx", "ball_vy",
                 "opp_goal_x", "opp_goal_y", "own_goal_x", "own_goal_y", "can_kick"]
        high = [1.5, 0.9, 1.0, 1.0, *_VEC, 1.0, 1.0, *_VEC, *_VEC, 1.0]
        low = [-h for h in high]
        low[12] = 0.0
        for kind, n in (("mate", self.n_mates), ("opp", self.n_opps)):
            for i in range(n):
                names += [f"{kind}{i}_x", f"{kind}{i}_y"]
                high += list(_VEC)
                low += [-v for v in _VEC]
        self.names = tuple(names)
        self.low = np.array(low, dtype=np.float64)
        self.high = np.array(high, dtype=np.float64)
        self.space = spaces.Box(self.low.copy(), self.high.copy(), dtype=np.float64)

    def observe(self, dt: float, prev_ball: tuple[float, float] | None = None) -> np.ndarray:
        """The observation now; ``prev_ball`` is the ball's position one simulation step ago
        (``dt`` seconds), None at an episode's start (velocity 0)."""
        r = self.robot
        f = self.flip
        ball = r.get_ball(-1)
        bx = r.x + ball.x
        by = r.y + ball.y
        prev = prev_ball if prev_ball is not None else (bx, by)
        st = r.get_steer_heading(-1)
        opp = r.get_opponents_goal(-1)
        own = r.get_our_goal(-1)
        out = [
            f * r.x, f * r.y, f * jm.cos(st), f * jm.sin(st),
            f * ball.x, f * ball.y, f * (bx - prev[0]) / dt, f * (by - prev[1]) / dt,
            f * opp.x, f * opp.y, f * own.x, f * own.y,
            1.0 if r.can_kick(-1) else 0.0,
        ]
        for vectors, n in ((r.get_teammates(-1), self.n_mates), (r.get_opponents(-1), self.n_opps)):
            for i in range(n):
                if i < len(vectors):
                    out += [f * vectors[i].x, f * vectors[i].y]
                else:
                    out += [0.0, 0.0]
        return np.clip(np.array(out, dtype=np.float64), self.low, self.high)


def discrete_action_space() -> spaces.Discrete:
    return spaces.Discrete(len(SOCCER_ACTIONS))


def continuous_action_space() -> spaces.Box:
    return spaces.Box(np.array([-1.0, 0.0, -1.0], dtype=np.float32),
                      np.array([1.0, 1.0, 1.0], dtype=np.float32), dtype=np.float32)


def _field_heading(robot: Any, attack_heading: float, mirror: bool) -> float:
    return attack_heading + (pi if (mirror and robot.east) else 0.0)


def decode_discrete(robot: Any, action: int, mirror: bool = True) -> Command:
    """The :class:`Command` of discrete soccer action ``action`` for ``robot``."""
    a = int(action)
    if a == 0:
        return Command(None, 0.0, False)
    if 1 <= a <= 8:
        return Command(_field_heading(robot, (a - 1) * pi / 4, mirror), 1.0, False)
    if a == 9:
        ball = robot.world.ball
        return Command(jm.atan2(ball.y - robot.y, ball.x - robot.x), 1.0, False)
    if a == 10:
        return Command(jm.atan2(0.0 - robot.y, robot.goal_x - robot.x), 0.0, True)
    raise ValueError(f"soccer action {action!r} is outside 0..{len(SOCCER_ACTIONS) - 1}")


def decode_continuous(robot: Any, action: Any, mirror: bool = True) -> Command:
    """The :class:`Command` of a continuous action ``[heading/π, speed, kick]``."""
    a = np.asarray(action, dtype=np.float64).reshape(-1)
    heading = min(1.0, max(-1.0, float(a[0]))) * pi
    speed = min(1.0, max(0.0, float(a[1])))
    return Command(_field_heading(robot, heading, mirror), speed, bool(a[2] > 0.0))
