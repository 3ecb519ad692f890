"""``tbsim/SoccerRobot-v0``: one robot of any SoccerBots .dsc learns; the others play on.

The chosen robot line (``robot="west_0"``: the first West robot in file order; or an entity
index) is driven by the environment through :class:`tbsim.envs.external.ExternalControl`;
every other robot keeps the control system its .dsc names, so the learner plays with and
against the stock teams (or any plugin team). Observations are the robot's own SocSmall sensor
readings (:mod:`tbsim.envs.soccer_io`), actions the soccer action sets there.

Episodes, rewards and ends are :class:`tbsim.envs.match.SoccerMatch`'s: a game from kick-off
with ±1 per goal (``robocup.dsc``), or a learning scenario's referee episodes (``shooting.dsc``,
``interception.dsc``: the paper's rewards, with low-level control and sensor observations
instead of the paper's state variables and action sets).

Seeding: ``reset(seed=s)`` builds the kernel with seed ``s`` (the ``tbsim run --seed`` game, or
the native learning run's episode 0); later ``reset()`` calls draw the next game's seed from the
environment's generator (games) or go to the next referee episode (scenarios).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any, ClassVar

import gymnasium as gym
import numpy as np

from tbsim.envs.match import SoccerMatch, agent_names
from tbsim.envs.rendering import (
    RENDER_FPS,
    RENDER_MODES,
    check_render_mode,
    render_frame,
)
from tbsim.envs.session import load_scene
from tbsim.envs.soccer_io import (
    SOCCER_ACTIONS,
    continuous_action_space,
    discrete_action_space,
)
from tbsim.errors import TbsimError

__all__ = ["SoccerRobotEnv", "resolve_agent"]


def resolve_agent(scene: Any, robot: str | int) -> tuple[str, int]:
    """(agent name, entity index) of ``robot``: an agent name such as ``west_0`` or an entity
    index of a robot line."""
    names = agent_names(scene)
    if isinstance(robot, str):
        if robot not in names:
            raise TbsimError(f"{scene.path}: no robot {robot!r}; the robots are "
                             + ", ".join(names))
        return robot, names[robot]
    index = int(robot)
    for name, i in names.items():
        if i == index:
            return name, i
    raise TbsimError(f"{scene.path}: entity {index} is not a robot line")


class SoccerRobotEnv(gym.Env):
    """One learning SocSmall robot in a .dsc scene (default: ``robocup.dsc``'s ``west_0``).

    ``continuous``: ``Box([-1, 0, -1], [1, 1, 1])`` (heading/π, speed, kick) instead of the 11
    discrete soccer actions. ``mirror``: East robots observe and steer in a frame turned by 180°.
    ``max_steps``: a cap in decisions (None: the game's length / the scenario's cap).
    ``gamma``: discount of the per-step rewards summed over ``decision_interval`` steps.
    ``options``: scene options as with ``--set``; ``reset(options=...)`` for one episode.
    ``paths``: directories of team modules, as ``tbsim run --path``.
    """

    metadata: ClassVar[dict[str, Any]] = {"render_modes": RENDER_MODES, "render_fps": RENDER_FPS}

    def __init__(self, scene: Any = "robocup", robot: str | int = "west_0", *,
                 continuous: bool = False, mirror: bool = True, max_steps: int | None = None,
                 decision_interval: int = 1, gamma: float = 1.0, terminate_on_goal: bool = False,
                 reward_goal: float = 1.0, reward_concede: float = -1.0,
                 options: Mapping[str, Any] | None = None, math: str = "exact",
                 paths: Sequence[str] = (), render_mode: str | None = None,
                 render_width: int = 480) -> None:
        check_render_mode(render_mode)
        self.render_mode = render_mode
        self.render_width = int(render_width)
        self.scene = load_scene(scene)
        self.agent, index = resolve_agent(self.scene, robot)
        self.match = SoccerMatch(self.scene, {self.agent: index}, continuous=continuous,
                                 mirror=mirror, options=options, math=math,
                                 decision_interval=decision_interval, gamma=gamma,
                                 max_steps=max_steps, terminate_on_goal=terminate_on_goal,
                                 reward_goal=reward_goal, reward_concede=reward_concede,
                                 paths=paths)
        self.match.build(0)  # a probe world fixes the observation layout
        observer = self.match.observers[self.agent]
        self.observation_space = observer.space
        self.observation_names = observer.names
        self.referee_mode = self.match.referee is not None
        self.match.close()
        self.continuous = bool(continuous)
        self.action_space = continuous_action_space() if continuous else discrete_action_space()
        self.action_names = None if continuous else SOCCER_ACTIONS
        self._done = True
        self._kernel_seed: int | None = None

    def reset(self, *, seed: int | None = None,
              options: dict[str, Any] | None = None) -> tuple[np.ndarray, dict[str, Any]]:
        super().reset(seed=seed)
        m = self.match
        if seed is not None:
            kernel_seed, episode = int(seed), 0
        elif self.referee_mode and self._kernel_seed is not None:
            kernel_seed, episode = self._kernel_seed, m.next_episode
        else:
            kernel_seed, episode = int(self.np_random.integers(0, 2**31 - 1)), 0
        self._kernel_seed = kernel_seed
        m.build(kernel_seed, episode, options)
        m.warm_up()
        self._done = False
        obs = m.observations()[self.agent]
        info: dict[str, Any] = {"kernel_seed": kernel_seed, "sim_time": m.session.sim_time}
        if m.referee is not None:
            info.update(episode_index=m.referee.episode,
                        episode_seed=np.uint64(m.referee.current_seed))
        return obs, info

    def step(self, action: Any) -> tuple[np.ndarray, float, bool, bool, dict[str, Any]]:
        if self._done or self.match.session is None:
            raise TbsimError("the episode is over: call reset() before step()")
        m = self.match
        m.set_actions({self.agent: action})
        rewards, terminated, truncated, info = m.advance()
        obs = m.final_observations()[self.agent]
        self._done = terminated or truncated
        return obs, float(rewards[self.agent]), terminated, truncated, info

    def render(self) -> np.ndarray | None:
        if self.render_mode is None:
            gym.logger.warn("render() without a render_mode: make the environment with "
                            "render_mode='rgb_array'")
            return None
        s = self.match.session
        if s is None:
            raise TbsimError("render() before reset(): there is no world to draw yet")
        return render_frame(s.world, self.scene, s.sim_time, self.render_width)

    def close(self) -> None:
        self.match.close()
        self._done = True

    @property
    def world(self) -> Any:
        return None if self.match.session is None else self.match.session.world
