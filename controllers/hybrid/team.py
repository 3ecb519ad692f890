"""``HybridTeam``: the control system of every robot of a hybrid side (see the package docstring).

Each step the robot senses through its own SocSmall sensors, posts a :class:`~.board.Report` on
its side's board, reads its role from the side's one decision for this step, and runs that role's
behaviour (:mod:`.skills`).
"""

from __future__ import annotations

from math import sqrt
from typing import Any

from tbsim import jmath as jm
from tbsim.kernel.control import OK, ControlSystem
from tbsim.soccer.robot import GOAL_X

from tbsim.controllers.hybrid.board import Report, TeamBoard, board_of
from tbsim.controllers.hybrid.settings import (
    HybridSettings,
    declared_hybrid_options,
    read_hybrid_settings,
)
from tbsim.controllers.hybrid.skills import Skills, drive_to, kick_if_forward, load_skill
from tbsim.controllers.learning.shooter import aim_and_kick

__all__ = ["HybridTeam"]

GOALIE_LINE = GOAL_X - 0.10
GOALIE_Y = 0.25
CLEAR_RADIUS = 0.25  # the goalie clears a ball this close to it inside its area


def _clip(v: float, lo: float, hi: float) -> float:
    return lo if v < lo else hi if v > hi else v


class HybridTeam(ControlSystem):
    """One robot of a team whose roles come from a team-level deliberation (Fig. 4(b))."""

    robot_kind = "SocSmall"
    declared_options = declared_hybrid_options()

    def configure(self) -> None:
        r = self.robot
        self.settings: HybridSettings = read_hybrid_settings(self.options, r.east)
        s = self.settings
        learned = s.skills == "learned"
        shooter = (load_skill(self.context, "shooting", s.shooter_weights, s.unseen)
                   if learned and s.learned_shooter else None)
        interceptor = (load_skill(self.context, "interception", s.interceptor_weights, s.unseen)
                       if learned and s.learned_interceptor else None)
        self.skills = Skills(r, shooter, interceptor)
        self.board: TeamBoard = board_of(self.context, r.east, self._make_board)
        self.num = r.get_player_number(-1)
        self.team_size = 1 + len(r.get_teammates(-1))
        self.sign = 1.0 if r.get_position(-1).x + r.get_opponents_goal(-1).x > 0 else -1.0
        self._last_t: int | None = None

    def _make_board(self) -> TeamBoard:
        policy = None
        if self.settings.role_policy == "sarsa":
            from tbsim.controllers.hybrid.role_learner import RolePolicy
            policy = RolePolicy(self.context, self.options, self.robot.east, self.seed)
        return TeamBoard(self.settings, policy)

    def trial_end(self) -> None:
        policy = self.board.policy
        if policy is not None and self.num == 0:
            policy.trial_end(self.board)

    # -- stepping ----------------------------------------------------------------------------
    def step(self) -> int:
        r = self.robot
        t = r.get_time()
        last = self._last_t
        if last is None or t <= last:
            dt = 0.05
            self.skills.intercept_adapter.reset()
        else:
            dt = (t - last) / 1000.0
        self._last_t = t
        sign = self.sign
        p = r.get_position(t)
        b = r.get_ball(t)
        bx = p.x + b.x
        by = p.y + b.y
        opp_ball = 9.0
        for o in r.get_opponents(t):
            d = sqrt((o.x - b.x) ** 2 + (o.y - b.y) ** 2)
            if d < opp_ball:
                opp_ball = d
        report = Report(sign * p.x, p.y, sign * bx, by, opp_ball, r.get_just_scored(t))
        self.skills.sense(dt)
        role, slot = self.board.role_of(self.num, t, report, self.team_size)
        self.role = role
        if role == "shooter":
            self.skills.shoot(dt)
        elif role == "dribbler":
            self.skills.dribble(dt)
        elif role == "interceptor":
            self.skills.intercept(sign)
        elif role == "goalie":
            self._goalie(report, b.x, b.y, dt)
        elif role == "defender":
            self._defend(report, slot, dt)
        else:
            self._support(report, slot, dt)
        return OK

    def _go(self, rep: Report, mx: float, my: float, dt: float) -> None:
        """Drive to the mirrored point (mx, my), kicking forward if the ball comes."""
        drive_to(self.robot, self.sign * (mx - rep.x), my - rep.y, dt)
        kick_if_forward(self.robot, self.sign)

    def _goalie(self, rep: Report, rbx: float, rby: float, dt: float) -> None:
        near = sqrt(rbx * rbx + rby * rby) < CLEAR_RADIUS
        if near and rep.bx < -GOAL_X + 0.45 and abs(rep.by) < 0.45:
            away = jm.atan2(rep.by, rep.bx + GOAL_X)  # our goal centre -> ball, mirrored
            heading = away if self.sign > 0 else jm.atan2(rep.by, -(rep.bx + GOAL_X))
            aim_and_kick(self.robot, (rbx, rby), heading, dt)
            return
        self._go(rep, -GOALIE_LINE, _clip(rep.by, -GOALIE_Y, GOALIE_Y), dt)

    def _defend(self, rep: Report, slot: int, dt: float) -> None:
        gx = -GOAL_X
        ux = rep.bx - gx
        uy = rep.by
        span = sqrt(ux * ux + uy * uy)
        if span < 1e-9:
            self._go(rep, gx + 0.3, 0.0, dt)
            return
        depth = min(0.30 + 0.30 * slot, max(0.10, span - 0.15))
        self._go(rep, gx + depth * ux / span, depth * uy / span, dt)

    def _support(self, rep: Report, slot: int, dt: float) -> None:
        side = -0.35 if rep.by >= 0 else 0.35
        mx = _clip(rep.bx + 0.40 - 0.35 * slot, -0.30, 0.90)
        self._go(rep, mx, side if slot % 2 == 0 else -side * 0.5, dt)

    def report(self) -> dict[str, Any]:
        """The side's role statistics (steps spent in each role, summed over robots)."""
        return dict(self.board.role_steps)
