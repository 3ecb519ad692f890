"""The team-level deliberation of one side: one decision per simulation step, shared by its robots.

The board lives in the run's context (``context.shared_state``), one per side, never in a module
global. Every robot posts what its own sensors report (its position, the ball, the nearest
opponent to the ball); the first robot of the side to step at time t takes the decision for
everyone, from the freshest reports (its own of step t, its teammates' of step t − 1 — they have
not stepped yet); the others read it. So the five robots always act on the same role table.

Roles (all positions in the side's mirrored frame, attacking +x):

* ``goalie``: player 0 (option ``goalie=fixed``) or the robot nearest our goal (``nearest``);
* the field player nearest the ball is the *ball player*: ``interceptor`` when the ball moves
  faster than ``intercept_speed`` and is farther than ``intercept_near``; else ``shooter`` within
  ``shoot_range`` of the attacked goal; else ``dribbler``;
* of the others, the ``defenders`` nearest our goal are ``defender`` (slot 0 nearest), the rest
  ``support``.
"""

from __future__ import annotations

from dataclasses import dataclass
from math import sqrt
from typing import Any

from tbsim.soccer.robot import GOAL_X

from tbsim.controllers.hybrid.settings import HybridSettings

__all__ = ["Report", "TeamBoard", "ROLES", "board_of"]

ROLES = ("goalie", "interceptor", "shooter", "dribbler", "defender", "support")


@dataclass
class Report:
    """What one robot sensed this step, mirrored (x × sign): its position, the ball's
    position, and the distance from the ball to the nearest opponent it sees."""

    x: float
    y: float
    bx: float
    by: float
    opp_ball: float
    scored: int


class TeamBoard:
    """One side's role table, recomputed once per step (see the module docstring)."""

    def __init__(self, settings: HybridSettings, policy: Any = None) -> None:
        self.settings = settings
        self.policy = policy  # a role learner choosing ``defenders``, or None (rules)
        self.reports: dict[int, Report] = {}
        self.decided_at: int | None = None
        self.roles: dict[int, tuple[str, int]] = {}
        self.ball = (0.0, 0.0)
        self.ball_v = (0.0, 0.0)
        self._prev: tuple[int, float, float] | None = None
        self.defenders = settings.defenders
        self.role_steps = {r: 0 for r in ROLES}

    def reset(self) -> None:
        """A new trial: forget the last one's reports and ball history."""
        self.reports.clear()
        self.decided_at = None
        self._prev = None
        self.ball_v = (0.0, 0.0)

    def role_of(self, num: int, t: int, report: Report, team_size: int) -> tuple[str, int]:
        """Post ``report`` for player ``num`` and return its (role, slot) for time ``t``."""
        if self.decided_at is not None and t < self.decided_at:
            self.reset()
        self.reports[num] = report
        if self.decided_at != t:
            self._decide(t, report, team_size)
        return self.roles.get(num, ("support", 0))

    def _decide(self, t: int, fresh: Report, team_size: int) -> None:
        self.decided_at = t
        bx, by = fresh.bx, fresh.by
        if self._prev is not None and t > self._prev[0]:
            dt = (t - self._prev[0]) / 1000.0
            self.ball_v = ((bx - self._prev[1]) / dt, (by - self._prev[2]) / dt)
        self._prev = (t, bx, by)
        self.ball = (bx, by)
        if self.policy is not None:
            self.defenders = self.policy.decide(t, self, fresh)
        s = self.settings
        reps = self.reports
        players = sorted(set(reps) | set(range(team_size)))
        known = [n for n in players if n in reps]
        if s.goalie == "nearest" and known:
            goalie = min(known, key=lambda n: ((reps[n].x + GOAL_X) ** 2 + reps[n].y ** 2, n))
        else:
            goalie = 0
        roles: dict[int, tuple[str, int]] = {goalie: ("goalie", 0)}
        field = [n for n in known if n != goalie]
        field.sort(key=lambda n: ((reps[n].x - bx) ** 2 + (reps[n].y - by) ** 2, n))
        if field:
            ball_player = field[0]
            r = reps[ball_player]
            dist = sqrt((r.x - bx) ** 2 + (r.y - by) ** 2)
            speed = sqrt(self.ball_v[0] ** 2 + self.ball_v[1] ** 2)
            to_goal = sqrt((GOAL_X - bx) ** 2 + by * by)
            if speed > s.intercept_speed and dist > s.intercept_near:
                role = "interceptor"
            elif to_goal < s.shoot_range:
                role = "shooter"
            else:
                role = "dribbler"
            roles[ball_player] = (role, 0)
            rest = field[1:]
            rest.sort(key=lambda n: ((reps[n].x + GOAL_X) ** 2 + reps[n].y ** 2, n))
            k = min(self.defenders, len(rest))
            for slot, n in enumerate(rest[:k]):
                roles[n] = ("defender", slot)
            for slot, n in enumerate(rest[k:]):
                roles[n] = ("support", slot)
        for n in players:  # robots not heard from yet (the first step) support
            roles.setdefault(n, ("support", n))
        self.roles = roles
        for role, _ in roles.values():
            self.role_steps[role] += 1


def board_of(context: Any, east: bool, make: Any) -> TeamBoard:
    """The side's board in the run's shared state (built by ``make()`` on first use)."""
    key = "tbsim.controllers.hybrid:" + ("east" if east else "west")
    state = context.shared_state(key, lambda: {"board": make()})
    return state["board"]  # type: ignore[no-any-return]
