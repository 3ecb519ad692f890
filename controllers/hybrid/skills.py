"""The behaviours the hybrid team's roles run: two learned skills and their scripted fallbacks,
and the scripted goalie, defender and support behaviours.

The learned skills are the drills' own: the same adapters (egocentric sensor calls, see
:mod:`tbsim.controllers.learning.adapters`), the same action sets and, for shooting, the same
aim-and-kick execution (:func:`tbsim.controllers.learning.shooter.aim_and_kick`), with weights
from ``tbsim learn`` played greedily (no exploration, no updates). Their scripted fallback is the
action a hand-written player would take: kick at the goal centre (shooting offset 0°), run at
the ball (interception offset 0°). So "learned vs scripted" isolates what learning chose.

Positions are handled in the side's *mirrored* frame (``sign`` × x, so every side attacks +x);
actuator headings are converted back to field axes.
"""

from __future__ import annotations

from math import cos, pi, radians, sqrt
from typing import Any

import numpy as np

from tbsim import jmath as jm
from tbsim.errors import TbsimError
from tbsim.geometry.units import best_turn_rad
from tbsim.learning import LearningFileError, load_agent

from tbsim.controllers.learning import store
from tbsim.controllers.learning.adapters import (
    INTERCEPTION_ACTIONS_DEG,
    SHOOTING_ACTIONS_DEG,
    SHOOTING_SPACE,
    INTERCEPTION_SPACE,
    InterceptionAdapter,
    ShootingAdapter,
    shooting_observation,
)
from tbsim.controllers.learning.shooter import aim_and_kick

__all__ = ["LearnedSkill", "SHOOT_CENTRE", "CHASE", "drive_to", "kick_if_forward", "load_skill"]

#: scripted actions: the index of offset 0° in each action set
SHOOT_CENTRE = SHOOTING_ACTIONS_DEG.index(0.0)
CHASE = INTERCEPTION_ACTIONS_DEG.index(0.0)
MAX_SPEED = 0.30
TURN_PER_STEP = radians(18.0)
FORWARD_KICK = radians(60.0)  # a scripted player kicks only when facing within this of +x


class LearnedSkill:
    """A trained agent played greedily; ``unseen="scripted"`` falls back to ``fallback`` in a
    state whose action values are all equal (one training never visited)."""

    def __init__(self, agent: Any, fallback: int, unseen: str) -> None:
        self.agent = agent
        self.fallback = fallback
        self.unseen = unseen
        self.calls = 0
        self.fallbacks = 0

    def action(self, observation: list[float]) -> int:
        """The first maximising action (deterministic: no random tie-breaking)."""
        q = self.agent.q(observation)
        self.calls += 1
        if self.unseen == "scripted" and float(q.max()) == float(q.min()):
            self.fallbacks += 1
            return self.fallback
        return int(np.argmax(q))


def load_skill(context: Any, scenario: str, path: str, unseen: str) -> LearnedSkill:
    """The run's copy of the skill in ``path`` (loaded once per run, kept in its context)."""
    space = SHOOTING_SPACE if scenario == "shooting" else INTERCEPTION_SPACE
    actions = SHOOTING_ACTIONS_DEG if scenario == "shooting" else INTERCEPTION_ACTIONS_DEG
    name = f"hybrid:{scenario}:{unseen}:{path}"
    stored = store.get(context, name)
    if stored is None:
        try:
            agent = load_agent(path, require={"scenario": scenario, "state": list(space.names),
                                              "actions_deg": list(actions)})
        except (LearningFileError, OSError) as exc:
            raise TbsimError(f"HybridTeam: {scenario} weights {path}: {exc}") from None
        agent.set_learning(False)
        fallback = SHOOT_CENTRE if scenario == "shooting" else CHASE
        stored = store.StoredLearner(LearnedSkill(agent, fallback, unseen), {"path": path},
                                     "HybridTeam")
        store.put(context, name, stored)
    return stored.agent  # type: ignore[no-any-return]


def drive_to(r: Any, dx: float, dy: float, dt: float, top: float = 1.0) -> None:
    """Steer to the point robot + (dx, dy) (field axes) and slow down on arrival, turning first
    when it lies behind (the scripted goalie's driving)."""
    dist = sqrt(dx * dx + dy * dy)
    if dist < 0.005:
        r.set_speed(-1, 0.0)
        return
    heading = jm.atan2(dy, dx)
    r.set_steer_heading(-1, heading)
    residual = max(0.0, abs(best_turn_rad(r.get_steer_heading(-1), heading)) - TURN_PER_STEP)
    r.set_speed(-1, min(top, dist / (MAX_SPEED * dt)) * max(0.0, cos(residual)))


def kick_if_forward(r: Any, sign: float) -> bool:
    """Kick when the ball is in the kicker and the robot faces the attacked half."""
    if not r.can_kick(-1):
        return False
    h = r.get_steer_heading(-1)
    forward = 0.0 if sign > 0 else pi
    if abs(best_turn_rad(h, forward)) <= FORWARD_KICK:
        r.kick(-1)
        return True
    return False


class Skills:
    """One robot's skill executors (adapters keep their per-robot observation history)."""

    def __init__(self, robot: Any, shooter: LearnedSkill | None,
                 interceptor: LearnedSkill | None) -> None:
        self.robot = robot
        self.shoot_adapter = ShootingAdapter(robot, require_goalie=False)
        self.intercept_adapter = InterceptionAdapter(robot)
        self.shooter = shooter
        self.interceptor = interceptor
        self._icpt_obs: list[float] = []
        self._icpt_bearing = 0.0

    def sense(self, dt: float) -> None:
        """Every step: move the interception history on (as the drill's player does)."""
        self._icpt_obs, self._icpt_bearing = self.intercept_adapter.observe(dt)

    def shoot(self, dt: float) -> bool:
        """Aim and kick at the learned (or scripted) direction; True on the kicking step."""
        a = self.shoot_adapter
        rb, bg, bk = a.vectors()
        if self.shooter is None:
            action = SHOOT_CENTRE
        else:
            action = self.shooter.action(shooting_observation(bg, bk, a.sign))
        heading = jm.atan2(bg[1], bg[0]) + a.offsets_rad[action]
        return aim_and_kick(self.robot, rb, heading, dt)

    def dribble(self, dt: float) -> bool:
        """Scripted: aim and kick at the attacked goal's centre from wherever the ball is."""
        a = self.shoot_adapter
        rb, bg, _ = a.vectors()
        return aim_and_kick(self.robot, rb, jm.atan2(bg[1], bg[0]), dt)

    def intercept(self, sign: float) -> None:
        """Steer at the learned (or scripted: straight at the ball) heading, full speed."""
        action = CHASE if self.interceptor is None else self.interceptor.action(self._icpt_obs)
        r = self.robot
        r.set_steer_heading(-1, self._icpt_bearing + self.intercept_adapter.offsets_rad[action])
        r.set_speed(-1, 1.0)
        kick_if_forward(r, sign)
