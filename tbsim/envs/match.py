"""A soccer scene with some robots driven from outside: the engine of the general environments.

:class:`SoccerMatch` replaces the control system of the chosen robot lines by
:class:`tbsim.envs.external.ExternalControl`; every other robot keeps the control system its
.dsc names. It builds the kernel, turns actions into commands, steps, and reports rewards and
episode ends, for one agent (:mod:`tbsim.envs.robot`) or many (:mod:`tbsim.envs.team`).

Two kinds of episodes:

* **game** (a scene without an episode referee, e.g. ``robocup.dsc``): an episode is one kernel
  trial from kick-off. Each agent's reward is ``reward_goal`` when its team scores and
  ``reward_concede`` when the other team does (SoccerBots' own goal test and kick-off reset).
  The game's end (the scene's ``timeout``) or ``max_steps`` decisions truncate; with
  ``terminate_on_goal`` a goal terminates.
* **referee** (a learning scenario, e.g. ``shooting.dsc``): the referee's episodes, rewards and
  ends, as in :mod:`tbsim.envs.scenario`; every agent receives the referee's reward. Each reset
  builds the world at the next episode (the native runner's resume), so episode ``e`` of seed
  ``s`` is the native run's episode ``e``.

Seeding: ``build(seed)`` is the kernel seed; a game episode is fixed by it.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np

from tbsim.envs.external import EXTERNAL_CONTROL_NAMES, HOLD
from tbsim.envs.session import (
    KernelSession,
    option_strings,
    scene_has_referee,
    with_control,
)
from tbsim.envs.soccer_io import SoccerObserver, decode_continuous, decode_discrete
from tbsim.errors import TbsimError

__all__ = ["SoccerMatch", "agent_names", "side_robots"]

WEST, EAST = "west", "east"


def side_robots(scene: Any) -> dict[str, list[int]]:
    """Entity indices of the robot lines on each side, in file order (West: x < 0 in the file,
    as SocSmallSim decides)."""
    from tbsim.dsc import RobotEntity

    sides: dict[str, list[int]] = {WEST: [], EAST: []}
    for index, e in enumerate(scene.entities):
        if isinstance(e, RobotEntity):
            sides[WEST if e.x < 0 else EAST].append(index)
    return sides


def agent_names(scene: Any) -> dict[str, int]:
    """Every robot's agent name (``west_0``, …, ``east_0``, …) → entity index."""
    out: dict[str, int] = {}
    for side, indices in side_robots(scene).items():
        for k, index in enumerate(indices):
            out[f"{side}_{k}"] = index
    return out


class SoccerMatch:
    """The robots ``agents`` (agent name → entity index) of ``scene`` driven from outside."""

    def __init__(self, scene: Any, agents: Mapping[str, int], *, continuous: bool = False,
                 mirror: bool = True, options: Mapping[str, Any] | None = None,
                 math: str = "exact", decision_interval: int = 1, gamma: float = 1.0,
                 max_steps: int | None = None, terminate_on_goal: bool = False,
                 reward_goal: float = 1.0, reward_concede: float = -1.0,
                 paths: Sequence[str] = ()) -> None:
        if int(decision_interval) < 1:
            raise ValueError("decision_interval must be at least 1")
        if max_steps is not None and int(max_steps) < 1:
            raise ValueError("max_steps must be at least 1 (or None)")
        self.scene = scene
        self.agents = dict(agents)
        self.continuous = continuous
        self.mirror = mirror
        self.math = math
        self.decision_interval = int(decision_interval)
        self.gamma = float(gamma)
        self.max_steps = None if max_steps is None else int(max_steps)
        self.terminate_on_goal = terminate_on_goal
        self.reward_goal = float(reward_goal)
        self.reward_concede = float(reward_concede)
        self.options = option_strings(options)
        self.paths = tuple(paths)
        self._scene = with_control(scene, {i: EXTERNAL_CONTROL_NAMES[0]
                                           for i in self.agents.values()})
        self.session: KernelSession | None = None
        self.referee: Any = None
        self.seed = 0
        self.next_episode = 0

    # -- building ------------------------------------------------------------------------------
    def build(self, seed: int, episode: int = 0, extra: Mapping[str, Any] | None = None) -> None:
        """A fresh world: kernel seed ``seed``; in referee mode, at episode ``episode``;
        ``extra`` options (as with ``--set``) for this world only."""
        from tbsim.scenarios import find_referee

        if self.session is not None:
            self.session.close()
        opts = dict(self.options)
        opts.update(option_strings(extra))
        referee_scene = scene_has_referee(self.scene, self.paths)
        if referee_scene:
            opts.update({"episodes": "0", "first_episode": str(episode),
                         "decision_interval": str(self.decision_interval)})
            if self.max_steps is not None:
                opts["max_steps"] = str(self.max_steps)
        timeout = 0 if referee_scene else None
        s = KernelSession(self._scene, seed=seed, options=opts, math=self.math, timeout=timeout,
                          paths=self.paths)
        self.session = s
        self.seed = seed
        self.referee = find_referee(s.world)
        self.controllers = {name: s.controller_of(i) for name, i in self.agents.items()}
        self.observers = {name: SoccerObserver(c.robot, self.mirror)
                          for name, c in self.controllers.items()}
        self.ball = s.world.ball
        self._score = (self.ball.west_score, self.ball.east_score) if self.ball else (0, 0)
        self._prev_ball: tuple[float, float] | None = None
        self._ended: tuple[Any, ...] | None = None
        self.steps = 0
        self.next_episode = episode + 1
        if self.referee is not None:
            self.referee.add_observer(self._on_episode_end)
        if self.ball is None:
            raise TbsimError(f"{self.scene.path}: a soccer environment needs a ball")

    def _on_episode_end(self, record: Any) -> None:
        # observed before the referee places the next episode
        self._ended = (record, record.last_reward, self._observe_all())

    def warm_up(self) -> None:
        """Run the referee's warm-up steps (robots hold still) until play starts."""
        from tbsim.scenarios.referee import PLAY

        s = self.session
        assert s is not None
        if self.referee is None:
            return
        for c in self.controllers.values():
            c.command = HOLD
        while self.referee.phase != PLAY:
            self._remember_ball()
            if s.step():
                raise TbsimError("the kernel trial ended during an episode's warm-up")

    # -- observing and acting -------------------------------------------------------------------
    @property
    def dt(self) -> float:
        assert self.session is not None
        return self.session.kernel.timestep / 1000.0

    def _remember_ball(self) -> None:
        self._prev_ball = (self.ball.x, self.ball.y)

    def _observe_all(self) -> dict[str, Any]:
        dt = self.dt
        prev = self._prev_ball
        out = {}
        for name, o in self.observers.items():
            out[name] = o.observe(dt, prev)
        return out

    def observations(self) -> dict[str, Any]:
        return self._observe_all()

    def set_actions(self, actions: Mapping[str, Any]) -> None:
        decode = decode_continuous if self.continuous else decode_discrete
        for name, action in actions.items():
            c = self.controllers[name]
            c.command = decode(c.robot, action, self.mirror)

    def advance(self) -> tuple[dict[str, float], bool, bool, dict[str, Any]]:
        """Run one decision (``decision_interval`` steps, fewer at an end): per-agent rewards,
        terminated, truncated, and an info dict (``event``, ``outcome``, ``score``, ...)."""
        s = self.session
        assert s is not None
        ball = self.ball
        gamma = self.gamma
        acc = {name: 0.0 for name in self.agents}
        east_of = {name: c.robot.east for name, c in self.controllers.items()}
        disc = 1.0
        terminated = truncated = False
        goal = None
        game_over = False
        sim_steps = 0
        for _ in range(self.decision_interval):
            self._remember_ball()
            game_over = s.step()
            sim_steps += 1
            if self.referee is not None:
                if self._ended is not None:
                    record, last, _obs = self._ended
                    for name in acc:
                        acc[name] += disc * last
                    terminated = bool(record.terminal)
                    truncated = not terminated
                    break
                for name in acc:
                    acc[name] += disc * self.referee.last_reward
            else:
                w, e = ball.west_score, ball.east_score
                w0, e0 = self._score
                if w != w0 or e != e0:
                    self._score = (w, e)
                    goal = WEST if w != w0 else EAST
                    for name in acc:
                        ours = (goal == EAST) == east_of[name]
                        acc[name] += disc * (self.reward_goal if ours else self.reward_concede)
                    if self.terminate_on_goal:
                        terminated = True
                        break
            disc *= gamma
            if game_over:
                break
        self.steps += 1
        if game_over and not terminated:
            truncated = True
        if self.max_steps is not None and self.referee is None and self.steps >= self.max_steps \
                and not terminated:
            truncated = True
        info: dict[str, Any] = {"sim_time": s.sim_time, "steps": self.steps,
                                "sim_steps": sim_steps, "score": self._score_now()}
        if self.referee is not None:
            info["episode_index"] = self.referee.episode
            if self._ended is not None:
                record = self._ended[0]
                info.update(episode_index=record.episode, outcome=record.outcome,
                            episode_seed=np.uint64(record.episode_seed),
                            episode_return=record.reward)
        else:
            info["goal"] = goal
        return acc, terminated, truncated, info

    def final_observations(self) -> dict[str, Any]:
        """The observations after the last ``advance`` (the referee's end state if it ended)."""
        if self._ended is not None:
            return self._ended[2]
        return self._observe_all()

    def _score_now(self) -> tuple[int, int]:
        return (self.ball.west_score, self.ball.east_score)

    def state(self) -> list[float]:
        """The field state in field axes: ball x, y, then every robot's x, y, cos, sin of its
        heading in file order (for centralised critics)."""
        from tbsim import jmath as jm

        assert self.session is not None
        out = [self.ball.x, self.ball.y]
        for r in self.session.world.robots:
            out += [r.x, r.y, jm.cos(r.st), jm.sin(r.st)]
        return out

    def close(self) -> None:
        if self.session is not None:
            self.session.close()
            self.session = None
