"""Cooperative learning (beyond the paper): a shared Sarsa(λ) learner for the team's role policy.

With ``hybrid_role_policy=sarsa`` the side's board asks one learner, shared by its five robots,
how many field players to keep in defence (0–3; the rest support the attack; the ball player and
the goalie keep their rules). It decides every ``role_interval`` steps from the team's sensed
state, tile coded (mirrored so both sides attack +x):

====================================  =====  ===============
variable                              tiles  range
====================================  =====  ===============
ball x                                8      [−1.37, 1.37] m
ball y                                4      [−0.76, 0.76] m
ball velocity along x                 4      [−0.6, 0.6] m/s
our nearest − their nearest to ball   6      [−1, 1] m
====================================  =====  ===============

Reward: +1 per goal scored, −1 per goal conceded (edges of ``get_just_scored``), 0 otherwise;
one match is one episode, truncated at its end (bootstrapped). The learner lives in the run's
context (it persists across the trials of a run); across matches it is carried in files:
``role_load`` starts from a saved learner, ``role_save`` writes it at each trial's end, in the
:mod:`tbsim.learning` format, so a sequence of matches resumes exactly (``tbsim experiment
cooperative``). Keys (after ``hybrid_``; defaults in brackets): ``role_interval`` [20 steps],
``role_alpha`` [0.1, summed over tilings], ``role_gamma`` [0.95 per decision], ``role_lambda``
[0.9], ``role_epsilon`` [0.1], ``role_tilings`` [8], ``role_learning`` [true], ``role_load``,
``role_save``.
"""

from __future__ import annotations

from math import sqrt
from typing import Any

import numpy as np

from tbsim.errors import TbsimError
from tbsim.learning import LearningFileError, load_agent, make_agent
from tbsim.scenarios.options import OptionReader
from tbsim.soccer.robot import GOAL_X

from tbsim.controllers.hybrid.settings import side_options
from tbsim.controllers.learning import store
from tbsim.controllers.learning.adapters import StateSpace

__all__ = ["RolePolicy", "ROLE_SPACE", "DEFENDER_CHOICES"]

ROLE_SPACE = StateSpace(
    ("ball_x", "ball_y", "ball_vx", "possession_margin"),
    (-GOAL_X, -0.76, -0.6, -1.0),
    (GOAL_X, 0.76, 0.6, 1.0),
    (8, 4, 4, 6),
    (False, False, False, False),
)
DEFENDER_CHOICES = (0, 1, 2, 3)
SCENARIO = "hybrid_roles"
_MASK64 = (1 << 64) - 1


class RolePolicy:
    """The side's role learner (see the module docstring); one per side and run."""

    def __init__(self, context: Any, options: dict[str, str], east: bool, seed: int) -> None:
        o = OptionReader(side_options(options, east), "HybridTeam")
        self.interval = o.int("hybrid_role_interval", 20, lo=1)
        alpha = o.float("hybrid_role_alpha", 0.1, lo=0.0)
        gamma = o.float("hybrid_role_gamma", 0.95, lo=0.0, hi=1.0)
        lam = o.float("hybrid_role_lambda", 0.9, lo=0.0, hi=1.0)
        epsilon = o.float("hybrid_role_epsilon", 0.1, lo=0.0, hi=1.0)
        tilings = o.int("hybrid_role_tilings", 8, lo=1, hi=64)
        learning = o.bool("hybrid_role_learning", True)
        self.load_path = o.str("hybrid_role_load")
        self.save_path = o.str("hybrid_role_save")
        name = "hybrid:roles:" + ("east" if east else "west")
        stored = store.get(context, name)
        if stored is None:
            if self.load_path:
                try:
                    agent = load_agent(self.load_path, require={"scenario": SCENARIO})
                except (LearningFileError, OSError) as exc:
                    raise TbsimError(f"hybrid_role_load: {exc}") from None
            else:
                ss = np.random.SeedSequence([int(seed) & _MASK64, 7])
                coder = ROLE_SPACE.coder(tilings, "random", int(ss.generate_state(1, np.uint32)[0]))
                agent = make_agent("sarsa", len(DEFENDER_CHOICES), None, coder,
                                   alpha=alpha / tilings, gamma=gamma, lam=lam, epsilon=epsilon,
                                   seed=np.random.SeedSequence([int(seed) & _MASK64, 8]),
                                   traces="replacing")
            stored = store.StoredLearner(agent, {"scenario": SCENARIO}, "HybridTeam")
            store.put(context, name, stored)
        self.agent = stored.agent
        self.agent.set_learning(learning)
        self.choices: list[int] = []
        self._reset_trial()

    def _reset_trial(self) -> None:
        self._steps = 0
        self._reward = 0.0
        self._started = False
        self._last_scored: int | None = None
        self._obs: list[float] | None = None
        self._action = 0

    def observation(self, board: Any) -> list[float]:
        """The tile coder's inputs from the board's reports (clipped to the ranges)."""
        bx, by = board.ball
        ours = min((sqrt((r.x - bx) ** 2 + (r.y - by) ** 2) for r in board.reports.values()),
                   default=2.0)
        theirs = min((r.opp_ball for r in board.reports.values()), default=2.0)
        return ROLE_SPACE.clip([bx, by, board.ball_v[0], ours - theirs])

    def decide(self, t: int, board: Any, fresh: Any) -> int:
        """Called by the board once per step: returns the number of defenders."""
        if t == 0 or self._last_scored is None:
            if self._started:  # a new trial without trial_end (should not happen): close it
                self.agent.end(self._reward, observation=self._obs)
            self._reset_trial()
            self._last_scored = fresh.scored
        elif fresh.scored != self._last_scored:
            if fresh.scored != 0:
                self._reward += float(fresh.scored)
            self._last_scored = fresh.scored
        if self._steps % self.interval == 0:
            obs = self.observation(board)
            if not self._started:
                self._action = self.agent.start(obs)
                self._started = True
            else:
                self._action = self.agent.step(self._reward, obs)
            self._reward = 0.0
            self._obs = obs
            self.choices.append(self._action)
        self._steps += 1
        return DEFENDER_CHOICES[self._action]

    def trial_end(self, board: Any) -> None:
        """The match is over: a truncated episode (bootstrapped), then save if asked."""
        if self._started:
            self.agent.end(self._reward, observation=self.observation(board))
        self._reset_trial()
        if self.save_path:
            self.agent.save(self.save_path, metadata={"scenario": SCENARIO,
                                                      "state": list(ROLE_SPACE.names),
                                                      "defenders": list(DEFENDER_CHOICES)})
