"""Scenario B of Leng & Lim (2011): intercepting a kicked ball (spec ``learning.md`` §1.4).

Roles: the first robot of the description is the player.

Episode start (PAPER: "fixed points"; the values are DEFAULTs): ball at (``ball_x``, ``ball_y``)
= (0.30, 0.30), launched at ``launch_speed`` 0.5 m/s on heading ``launch_heading`` 180° through
the ball's own push (so GolfBallNoiseSim adds its U[0, 0.1) rad kick noise); with
``randomise_launch`` the speed is drawn from U[0.3, 0.5] and the heading from 180° + U[−20°, 20°]
(in that order). Player at (``player_x``, ``player_y``) = (−0.50, −0.30), facing the ball, 1.0 m
away. One warm-up step follows the launch, so that the first observation has a ball-position
history (the ball's velocity is a one-step difference).

Episode end (DEFAULT): *intercept* when the player's centre is within ``intercept_distance``
(0.08 m = robot radius + ball radius) of the ball's centre; the time cap (600 decisions = 30 s)
truncates. Rewards (PAPER): interception 0, every other step −0.1. Goals cannot end an episode:
the goal mouths act as walls (``goal_walls``) and the shot clock and stuck-ball reset are off, since
with −0.1 per step any early non-interception end would look attractive to the learner.
"""

from __future__ import annotations

from math import atan2, pi, radians, sqrt
from typing import TYPE_CHECKING, Any

import numpy as np

from tbsim import jmath as jm
from tbsim.errors import TbsimError
from tbsim.scenarios.options import OptionReader
from tbsim.scenarios.placement import launch_ball, place_ball, place_robot
from tbsim.scenarios.referee import EpisodeReferee, referee_options
from tbsim.soccer.ball import FIELD_X, GOAL_HALF_WIDTH

if TYPE_CHECKING:
    from tbsim.kernel.world import World

__all__ = ["InterceptionReferee", "INTERCEPTION_OUTCOMES"]

INTERCEPTION_OUTCOMES = ("intercept", "goal", "timeout")


class InterceptionReferee(EpisodeReferee):
    """Runs interception episodes (register name ``tbsim.scenarios.InterceptionReferee``)."""

    java_name = "tbsim.scenarios.InterceptionReferee"
    scenario = "interception"
    DEFAULT_MAX_STEPS = 600
    DEFAULT_STEP_REWARD = -0.1
    WARMUP_STEPS = 1
    #: the dictionary / --set options it reads (name, type, default, meaning, lo, hi)
    declared_options = referee_options(DEFAULT_MAX_STEPS, DEFAULT_STEP_REWARD) + (
        ("ball_x", "float", 0.30, "ball start x (m)", -1.3, 1.3),
        ("ball_y", "float", 0.30, "ball start y (m)", -0.7, 0.7),
        ("player_x", "float", -0.50, "player start x (m)", -1.3, 1.3),
        ("player_y", "float", -0.30, "player start y (m)", -0.7, 0.7),
        ("launch_speed", "float", 0.5, "ball launch speed (m/s)", 0.0),
        ("launch_heading", "float", 180.0, "ball launch heading (degrees)"),
        ("randomise_launch", "bool", False, "draw speed and heading per episode"),
        ("launch_speed_min", "float", 0.3, "random launch: lowest speed (m/s)", 0.0),
        ("launch_speed_max", "float", 0.5, "random launch: highest speed (m/s; >= the lowest)"),
        ("launch_heading_spread", "float", 20.0, "random launch: heading spread (± degrees)", 0.0),
        ("intercept_distance", "float", 0.08, "player-ball centre distance that intercepts (m)",
         0.0),
        ("reward_intercept", "float", 0.0, "reward of an interception"),
        ("goal_walls", "bool", True, "the goal mouths act as walls"),
    )

    def configure_scenario(self, options: OptionReader, world: "World") -> None:
        if not world.robots:
            raise TbsimError("InterceptionReferee: the description has no robot to be the player")
        self.player = world.robots[0]
        o = options
        self.ball_x = o.float("ball_x", 0.30, lo=-1.3, hi=1.3)
        self.ball_y = o.float("ball_y", 0.30, lo=-0.7, hi=0.7)
        self.player_x = o.float("player_x", -0.50, lo=-1.3, hi=1.3)
        self.player_y = o.float("player_y", -0.30, lo=-0.7, hi=0.7)
        self.launch_speed = o.float("launch_speed", 0.5, lo=0.0)
        self.launch_heading = o.float("launch_heading", 180.0)  # degrees
        self.randomise_launch = o.bool("randomise_launch", False)
        self.speed_min = o.float("launch_speed_min", 0.3, lo=0.0)
        self.speed_max = o.float("launch_speed_max", 0.5, lo=self.speed_min)
        self.heading_spread = o.float("launch_heading_spread", 20.0, lo=0.0)  # ± degrees
        self.intercept_distance = o.float("intercept_distance", 0.08, lo=0.0)
        self.reward_intercept = o.float("reward_intercept", 0.0)
        self.goal_walls = o.bool("goal_walls", True)

    def start_episode(self, rng: np.random.Generator, noise_seed: int) -> None:
        if self.randomise_launch:
            speed = rng.uniform(self.speed_min, self.speed_max)
            heading = radians(self.launch_heading + rng.uniform(-self.heading_spread,
                                                                 self.heading_spread))
        else:
            speed = self.launch_speed
            heading = radians(self.launch_heading)
        bx, by = self.ball_x, self.ball_y
        place_ball(self.ball, bx, by, noise_seed)
        px, py = self.player_x, self.player_y
        place_robot(self.player, px, py, atan2(by - py, bx - px))
        if speed > 0.0:
            launch_ball(self.ball, speed, heading)
        self._w0 = self.ball.west_score
        self._e0 = self.ball.east_score

    def judge(self) -> str | None:
        b = self.ball
        p = self.player
        dx = p.x - b.x
        dy = p.y - b.y
        if sqrt(dx * dx + dy * dy) <= self.intercept_distance:
            return "intercept"
        if b.west_score != self._w0 or b.east_score != self._e0:
            return "goal"
        return None

    def terminal_reward(self, outcome: str) -> float:
        return self.reward_intercept if outcome == "intercept" else self.step_reward

    def maintain_rules(self) -> None:
        super().maintain_rules()
        if self.goal_walls:
            self._close_goal_mouths()

    def _close_goal_mouths(self) -> None:
        """Reflect the ball off the goal line inside the mouth, as the ball reflects off the end
        wall outside it: the ball's next move is computed here exactly as its step will compute
        it, and the velocity's x component flipped if that move would reach the line."""
        b = self.ball
        vx = b.vx
        vy = b.vy
        if vx == 0.0 or abs(b.x) + b.vr * self.dt + b.radius + 0.01 < FIELD_X:
            return  # at rest, or too far from either goal line to reach it in one step
        mt = jm.atan2(vy, vx)
        mr = sqrt(vx * vx + vy * vy) * self.dt
        ppx = b.x + mr * jm.cos(mt)
        ppy = b.y + mr * jm.sin(mt)
        if abs(ppy) > GOAL_HALF_WIDTH:
            return  # the ball's own wall rule applies there
        r = b.radius
        if vx > 0.0 and ppx + r >= FIELD_X:
            b._set_vx(-abs(vx))
        elif vx < 0.0 and ppx - r <= -FIELD_X:
            b._set_vx(abs(vx))

    def snapshot(self) -> dict[str, Any]:
        return {
            **super().snapshot(),
            "ball": [self.ball_x, self.ball_y],
            "player": [self.player_x, self.player_y],
            "launch_speed": self.launch_speed,
            "launch_heading_deg": self.launch_heading,
            "randomise_launch": self.randomise_launch,
            "launch_speed_range": [self.speed_min, self.speed_max],
            "launch_heading_spread_deg": self.heading_spread,
            "intercept_distance": self.intercept_distance,
            "reward_intercept": self.reward_intercept,
            "goal_walls": self.goal_walls,
        }
