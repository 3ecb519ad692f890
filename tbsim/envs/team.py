"""PettingZoo parallel environment for team play (spec ``learning.md`` §6.4).

Any number of robots per side of a SoccerBots .dsc learn; the rest keep the control systems
their robot lines name. All robots act on every simulation step, so the parallel API fits::

    from tbsim.envs.team import SoccerParallelEnv
    env = SoccerParallelEnv("robocup", west=2, east=0)     # west_0, west_1 learn
    obs, infos = env.reset(seed=3)
    while env.agents:
        actions = {a: env.action_space(a).sample() for a in env.agents}
        obs, rewards, terminations, truncations, infos = env.step(actions)

Agents are named ``west_k`` / ``east_k`` after the robot lines of each side in file order
(``west`` = the first ``west`` West robots, None = all of them; ``agents=[...]`` names them
directly). A robot line whose control class is ``ExternalControl`` is always an agent. Each agent
observes through its own SocSmall sensors (:class:`tbsim.envs.soccer_io.SoccerObserver`, mirrored
for East so both sides attack +x) and acts with the soccer action sets there. Rewards are per team
(+``reward_goal`` to the scorers, ``reward_concede`` to the others); the game's end or
``max_steps`` truncates every agent, ``terminate_on_goal`` terminates them at a goal; then
``agents`` is empty. ``paths`` are team directories, as with ``tbsim run --path``. ``state()``
is the whole field in field axes (ball, every robot's position and heading), for centralised
critics. ``west_team`` / ``east_team`` replace the control class of every robot line of that side
first (as ``tbsim batch --west/--east`` do), e.g. ``SoccerParallelEnv(west=5, east=0,
east_team="HybridTeam")`` trains five agents against the hybrid team of
:mod:`tbsim.controllers.hybrid`.

Seeding: ``reset(seed=s)`` plays the game of kernel seed ``s`` (``tbsim run --seed s`` with the
learners' robot lines driven from outside); later ``reset()`` calls draw their seeds from a
generator seeded by ``s``.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping, Sequence
from typing import Any, ClassVar

import numpy as np
from gymnasium import spaces
from pettingzoo import ParallelEnv

from tbsim.envs.external import EXTERNAL_CONTROL_NAMES
from tbsim.envs.match import SoccerMatch, agent_names, side_robots
from tbsim.envs.rendering import (
    RENDER_FPS,
    RENDER_MODES,
    check_render_mode,
    render_frame,
)
from tbsim.envs.session import load_scene
from tbsim.envs.soccer_io import continuous_action_space, discrete_action_space
from tbsim.errors import TbsimError

__all__ = ["SoccerParallelEnv", "choose_agents"]


def choose_agents(scene: Any, west: int | None, east: int | None,
                  agents: Iterable[str] | None = None) -> dict[str, int]:
    """Agent name → entity index of the learning robots (see the module docstring)."""
    names = agent_names(scene)
    sides = side_robots(scene)
    chosen: set[str] = set()
    if agents is not None:
        for a in agents:
            if a not in names:
                raise TbsimError(f"{scene.path}: no robot {a!r}; the robots are "
                                 + ", ".join(names))
            chosen.add(a)
    else:
        for side, count in (("west", west), ("east", east)):
            n = len(sides[side]) if count is None else int(count)
            if not 0 <= n <= len(sides[side]):
                raise TbsimError(f"{scene.path}: {side}={count}: that side has "
                                 f"{len(sides[side])} robots")
            chosen.update(f"{side}_{k}" for k in range(n))
    for name, index in names.items():
        if scene.entities[index].control_class in EXTERNAL_CONTROL_NAMES:
            chosen.add(name)
    if not chosen:
        raise TbsimError(f"{scene.path}: no learning robot chosen")
    return {name: index for name, index in names.items() if name in chosen}


class SoccerParallelEnv(ParallelEnv):
    """Team play in a .dsc: the chosen robots are agents, the others play their own code."""

    metadata: ClassVar[dict[str, Any]] = {"name": "tbsim_soccer_v0", "render_modes": RENDER_MODES,
                "render_fps": RENDER_FPS, "is_parallelizable": True}

    def __init__(self, scene: Any = "robocup", west: int | None = None, east: int | None = None,
                 *, agents: Iterable[str] | None = None, continuous: bool = False,
                 mirror: bool = True, max_steps: int | None = None, decision_interval: int = 1,
                 gamma: float = 1.0, terminate_on_goal: bool = False, reward_goal: float = 1.0,
                 reward_concede: float = -1.0, options: Mapping[str, Any] | None = None,
                 math: str = "exact", paths: Sequence[str] = (),
                 render_mode: str | None = None, render_width: int = 480,
                 west_team: str | None = None, east_team: str | None = None) -> None:
        check_render_mode(render_mode)
        self.render_mode = render_mode
        self.render_width = int(render_width)
        self.scene = load_scene(scene)
        if west_team or east_team:  # e.g. east_team="HybridTeam": learn against the hybrid team
            from tbsim.batch.specs import with_teams

            self.scene = with_teams(self.scene, west_team, east_team)
        chosen = choose_agents(self.scene, west, east, agents)
        self.match = SoccerMatch(self.scene, chosen, continuous=continuous, mirror=mirror,
                                 options=options, math=math,
                                 decision_interval=decision_interval, gamma=gamma,
                                 max_steps=max_steps, terminate_on_goal=terminate_on_goal,
                                 reward_goal=reward_goal, reward_concede=reward_concede,
                                 paths=paths)
        self.possible_agents = list(chosen)
        self.agents: list[str] = []
        self.match.build(0)  # a probe world fixes the observation layouts
        self._observation_spaces = {a: self.match.observers[a].space for a in self.possible_agents}
        n_state = len(self.match.state())
        self.match.close()
        self._action_spaces = {a: (continuous_action_space() if continuous
                                   else discrete_action_space()) for a in self.possible_agents}
        self.state_space = spaces.Box(-2.0, 2.0, shape=(n_state,), dtype=np.float64)
        self._rng = np.random.default_rng()
        self.kernel_seed: int | None = None

    def observation_space(self, agent: str) -> spaces.Space:
        return self._observation_spaces[agent]

    def action_space(self, agent: str) -> spaces.Space:
        return self._action_spaces[agent]

    def reset(self, seed: int | None = None,
              options: dict[str, Any] | None = None) -> tuple[dict[str, Any], dict[str, Any]]:
        m = self.match
        if seed is not None:
            self._rng = np.random.default_rng(seed)
            kernel_seed, episode = int(seed), 0
        elif m.referee is not None and self.kernel_seed is not None:
            kernel_seed, episode = self.kernel_seed, m.next_episode
        else:
            kernel_seed, episode = int(self._rng.integers(0, 2**31 - 1)), 0
        self.kernel_seed = kernel_seed
        m.build(kernel_seed, episode, options)
        m.warm_up()
        self.agents = list(self.possible_agents)
        obs = m.observations()
        info = {"kernel_seed": kernel_seed, "sim_time": m.session.sim_time}
        return obs, {a: dict(info) for a in self.agents}

    def step(self, actions: Mapping[str, Any]) -> tuple[dict[str, Any], dict[str, float],
                                                         dict[str, bool], dict[str, bool],
                                                         dict[str, Any]]:
        if not self.agents or self.match.session is None:
            raise TbsimError("the episode is over: call reset() before step()")
        m = self.match
        m.set_actions({a: act for a, act in actions.items() if a in self.agents})
        rewards, terminated, truncated, info = m.advance()
        obs = m.final_observations()
        agents = self.agents
        out = ({a: obs[a] for a in agents}, {a: float(rewards[a]) for a in agents},
               {a: terminated for a in agents}, {a: truncated for a in agents},
               {a: dict(info) for a in agents})
        if terminated or truncated:
            self.agents = []
        return out

    def state(self) -> np.ndarray:
        if self.match.session is None:
            raise TbsimError("state() before reset()")
        return np.clip(np.array(self.match.state(), dtype=np.float64), -2.0, 2.0)

    def render(self) -> np.ndarray | None:
        if self.render_mode is None:
            return None
        s = self.match.session
        if s is None:
            raise TbsimError("render() before reset(): there is no world to draw yet")
        return render_frame(s.world, self.scene, s.sim_time, self.render_width)

    def close(self) -> None:
        self.match.close()
        self.agents = []
