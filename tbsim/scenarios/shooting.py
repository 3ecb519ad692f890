"""Scenario A of Leng & Lim (2011): shooting past a goalie (spec ``learning.md`` §1.3).

Roles: the first robot of the description is the attacker; the first robot of the other team is
the goalie. The attacked goal is the attacker's opponents' goal (East, x = +1.37, for a West
attacker; everything below is mirrored for an East one).

Episode start (DEFAULT; the paper says only "in front of goal"), drawn in this order:
ball at rest ``ball_distance_min``–``max`` (0.4–0.8 m) in front of the goal line and
|y| <= ``ball_y_max`` (0.30); goalie on x = ``goalie_x`` (1.27) with |y| <= ``goalie_y_max``
(0.20), facing the ball's side of the goal line (north or south), and a first direction (north
or south, equally likely) for a patrolling goalie; attacker centre ``behind``
(0.08 m) behind the ball on the line goal centre -> ball, facing the goal centre.

Episode end (DEFAULT): *goal* (the ball scores in the attacked goal: SoccerBots' own goal test),
*saved* (goalie centre within ``touch_distance`` 0.08 m of the ball centre), *wide* (the ball is
turned back by the end wall outside the mouth), *stopped* (after a kick, speed below
``rest_speed`` 0.005 m/s), *own_goal* (the ball scores at the other end); the time cap (200
decisions) truncates. Rewards (PAPER eq. 12): goal +100, any miss 0, every other step −1.
"""

from __future__ import annotations

from math import atan2, pi, sqrt
from typing import TYPE_CHECKING, Any

import numpy as np

from tbsim.errors import TbsimError
from tbsim.scenarios.options import OptionReader
from tbsim.scenarios.placement import ball_speed, place_ball, place_robot
from tbsim.scenarios.referee import EpisodeReferee, referee_options
from tbsim.soccer.robot import GOAL_X

if TYPE_CHECKING:
    from tbsim.kernel.world import World

__all__ = ["ShootingReferee", "SHOOTING_OUTCOMES"]

SHOOTING_OUTCOMES = ("goal", "saved", "wide", "stopped", "own_goal", "timeout")


class ShootingReferee(EpisodeReferee):
    """Runs shooting episodes (register name ``tbsim.scenarios.ShootingReferee``)."""

    java_name = "tbsim.scenarios.ShootingReferee"
    scenario = "shooting"
    DEFAULT_MAX_STEPS = 200
    DEFAULT_STEP_REWARD = -1.0
    #: the dictionary / --set options it reads (name, type, default, meaning, lo, hi)
    declared_options = referee_options(DEFAULT_MAX_STEPS, DEFAULT_STEP_REWARD) + (
        ("ball_distance_min", "float", 0.4, "nearest ball start in front of the goal line (m)", 0.05),
        ("ball_distance_max", "float", 0.8, "farthest ball start (m; at least ball_distance_min)"),
        ("ball_y_max", "float", 0.30, "ball start |y| limit (m)", 0.0, 0.7),
        ("goalie_x", "float", 1.27, "goalie start |x| (m)", 0.0, 1.31),
        ("goalie_y_max", "float", 0.20, "goalie start |y| limit (m)", 0.0, 0.7),
        ("behind", "float", 0.08, "attacker start distance behind the ball (m)", 0.0),
        ("touch_distance", "float", 0.08, "goalie-ball centre distance that is a save (m)", 0.0),
        ("rest_speed", "float", 0.005, "ball speed below which a kicked ball has stopped (m/s)", 0.0),
        ("reward_goal", "float", 100.0, "reward of a goal"),
        ("reward_miss", "float", 0.0, "reward of every other episode end"),
    )

    def configure_scenario(self, options: OptionReader, world: "World") -> None:
        if not world.robots:
            raise TbsimError("ShootingReferee: the description has no robot to be the attacker")
        self.attacker = world.robots[0]
        self.goalie = next((r for r in world.robots if r.east != self.attacker.east), None)
        #: +1 when the attacked goal is the East one
        self.sign = 1.0 if self.attacker.goal_x > 0 else -1.0
        o = options
        self.ball_distance_min = o.float("ball_distance_min", 0.4, lo=0.05)
        self.ball_distance_max = o.float("ball_distance_max", 0.8, lo=self.ball_distance_min)
        self.ball_y_max = o.float("ball_y_max", 0.30, lo=0.0, hi=0.7)
        self.goalie_x = o.float("goalie_x", 1.27, lo=0.0, hi=1.31)
        self.goalie_y_max = o.float("goalie_y_max", 0.20, lo=0.0, hi=0.7)
        self.behind = o.float("behind", 0.08, lo=0.0)
        self.touch_distance = o.float("touch_distance", 0.08, lo=0.0)
        self.rest_speed = o.float("rest_speed", 0.005, lo=0.0)
        self.reward_goal = o.float("reward_goal", 100.0)
        self.reward_miss = o.float("reward_miss", 0.0)

    @property
    def goal_centre(self) -> tuple[float, float]:
        return (self.sign * GOAL_X, 0.0)

    def start_episode(self, rng: np.random.Generator, noise_seed: int) -> None:
        s = self.sign
        d = rng.uniform(self.ball_distance_min, self.ball_distance_max)
        by = rng.uniform(-self.ball_y_max, self.ball_y_max)
        gy = rng.uniform(-self.goalie_y_max, self.goalie_y_max)
        #: the patrolling goalie's first direction (+1 north, -1 south); tracking ignores it
        self.goalie_direction = 1.0 if rng.random() < 0.5 else -1.0
        bx = s * (GOAL_X - d)
        place_ball(self.ball, bx, by, noise_seed)
        gx0, gy0 = self.goal_centre
        ux, uy = bx - gx0, by - gy0  # goal centre -> ball
        n = sqrt(ux * ux + uy * uy)
        ax = bx + self.behind * ux / n
        ay = by + self.behind * uy / n
        place_robot(self.attacker, ax, ay, atan2(gy0 - ay, gx0 - ax))
        if self.goalie is not None:
            place_robot(self.goalie, s * self.goalie_x, gy, pi / 2 if by >= gy else -pi / 2)
        self._w0 = self.ball.west_score
        self._e0 = self.ball.east_score
        self._prev_vx = 0.0

    def judge(self) -> str | None:
        b = self.ball
        if b.west_score != self._w0 or b.east_score != self._e0:
            ours = (b.west_score != self._w0) == (self.sign > 0)
            return "goal" if ours else "own_goal"
        g = self.goalie
        if g is not None:
            dx = g.x - b.x
            dy = g.y - b.y
            if sqrt(dx * dx + dy * dy) <= self.touch_distance:
                return "saved"
        vx = self.sign * b.vx  # velocity towards the attacked goal
        if self._prev_vx > 0.0 and vx < 0.0 and self.sign * b.x >= GOAL_X - 0.1:
            return "wide"
        self._prev_vx = vx
        if self.kicked and ball_speed(b) < self.rest_speed:
            return "stopped"
        return None

    def terminal_reward(self, outcome: str) -> float:
        return self.reward_goal if outcome == "goal" else self.reward_miss

    def snapshot(self) -> dict[str, Any]:
        return {
            **super().snapshot(),
            "ball_distance": [self.ball_distance_min, self.ball_distance_max],
            "ball_y_max": self.ball_y_max,
            "goalie_x": self.goalie_x,
            "goalie_y_max": self.goalie_y_max,
            "behind": self.behind,
            "touch_distance": self.touch_distance,
            "rest_speed": self.rest_speed,
            "reward_goal": self.reward_goal,
            "reward_miss": self.reward_miss,
        }
