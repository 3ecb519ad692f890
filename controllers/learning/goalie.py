"""The scripted goalie of the shooting scenario (spec ``learning.md`` §1.3, DEFAULT).

It keeps to the line x = ±``goalie_x`` (1.27 m, 0.10 m in front of its goal line) and moves along
y at up to ``goalie_speed`` (default the SoccerBots top speed, 0.30 m/s), with the unchanged SocSmallSim physics: it turns at
most 2π rad/s and moves only along its heading, so it drives to its target point and turns first
when that point lies behind it.

``goalie tracking`` (default): the target is the ball's y clipped to ±``goalie_y_limit`` (0.25,
the posts). ``goalie patrol``: it bounces between the posts, starting north or south as the referee
drew for the episode (the literal reading of "moving north or south"; it makes the 4-variable state
partially observable, since the state has no goalie velocity).
"""

from __future__ import annotations

from math import cos, radians, sqrt

from tbsim import jmath as jm
from tbsim.geometry.units import best_turn_rad
from tbsim.kernel.control import DONE, OK, ControlSystem
from tbsim.plugins.options import Option
from tbsim.scenarios.options import OptionReader
from tbsim.scenarios.referee import find_referee
from tbsim.soccer.robot import GOAL_X

__all__ = ["ScriptedGoalie", "GOALIE_MODES"]

GOALIE_MODES = {"tracking": "tracking", "track": "tracking", "patrol": "patrol"}
MAX_SPEED = 0.30
TURN_PER_STEP = radians(18.0)
ARRIVED = 0.005


class ScriptedGoalie(ControlSystem):
    """Guards its own goal mouth by moving north and south on its goal line."""

    robot_kind = "SocSmall"
    declared_options = (
        Option("goalie", "choice", "tracking", "tracking follows the ball's y; patrol bounces"
               " between the posts", choices=tuple(GOALIE_MODES)),
        Option("goalie_x", "float", GOAL_X - 0.10, "goal line |x| it guards (m)",
               lo=0.0, hi=1.31),
        Option("goalie_y_limit", "float", 0.25, "|y| limit (m)", lo=0.0, hi=0.7),
        Option("goalie_speed", "float", MAX_SPEED, "speed (m/s)", lo=0.0, hi=MAX_SPEED),
    )

    def configure(self) -> None:
        o = OptionReader(self.options, "ScriptedGoalie")
        self.mode = o.choice("goalie", "tracking", GOALIE_MODES)
        self.line_x = (1.0 if self.robot.our_goal_x > 0 else -1.0) * o.float(
            "goalie_x", GOAL_X - 0.10, lo=0.0, hi=1.31)
        self.y_limit = o.float("goalie_y_limit", 0.25, lo=0.0, hi=0.7)
        self.speed = o.float("goalie_speed", MAX_SPEED, lo=0.0, hi=MAX_SPEED)
        self.referee = find_referee(self.robot.world)
        self._episode = None
        self._direction = 1.0

    def target_y(self, ball_y: float) -> float:
        y = self.robot.y
        if self.mode == "tracking":
            lim = self.y_limit
            return lim if ball_y > lim else -lim if ball_y < -lim else ball_y
        if self._direction > 0 and y >= self.y_limit - ARRIVED:
            self._direction = -1.0
        elif self._direction < 0 and y <= -self.y_limit + ARRIVED:
            self._direction = 1.0
        return self._direction * self.y_limit

    def step(self) -> int:
        r = self.robot
        ref = self.referee
        if ref is not None:
            if ref.finished:
                r.set_speed(-1, 0.0)
                return DONE
            if ref.episode != self._episode:
                self._episode = ref.episode
                self._direction = getattr(ref, "goalie_direction", 1.0)
        dt = ref.dt if ref is not None else 0.05
        ball = r.ball  # position sensor and get_ball(), read without their polar forms
        dx = self.line_x - r.x
        dy = self.target_y(ball.y) - r.y
        dist = sqrt(dx * dx + dy * dy)
        if dist < ARRIVED:
            r.set_speed(-1, 0.0)
            return OK
        heading = jm.atan2(dy, dx)
        r.set_steer_heading(-1, heading)
        residual = max(0.0, abs(best_turn_rad(r.get_steer_heading(-1), heading)) - TURN_PER_STEP)
        top = self.speed / MAX_SPEED
        r.set_speed(-1, min(top, dist / (MAX_SPEED * dt)) * max(0.0, cos(residual)))
        return OK
