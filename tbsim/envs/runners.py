"""Thin adapters between agents and environments (spec ``learning.md`` §6.2–§6.4).

* the single-agent runner is :func:`tbsim.learning.run_episode` (an agent with
  ``start``/``step``/``end`` on a Gymnasium-style environment);
* :func:`run_parallel_episode` — the multi-agent runner: one agent per controlled robot of a
  parallel (PettingZoo-style) environment;
* :class:`RLGlueEnvironment` — an RL-Glue-style facade (``env_start``, ``env_step``) over a
  Gymnasium environment, for code written against that interface.

None of them needs Gymnasium or PettingZoo itself; they only call the environments' methods.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

__all__ = ["ParallelEpisodeResult", "RLGlueEnvironment", "run_parallel_episode"]


@dataclass(frozen=True)
class ParallelEpisodeResult:
    """Per-agent undiscounted returns, the number of steps, and how the episode ended."""

    returns: dict[str, float]
    steps: int
    terminated: bool
    truncated: bool


def run_parallel_episode(env: Any, agents: Mapping[str, Any], *,
                         seed: int | None = None) -> ParallelEpisodeResult:
    """One episode of a parallel environment with one agent per environment agent.

    Every agent gets ``start`` after the reset, ``step`` on every tick, and ``end`` at its
    termination (no bootstrap) or truncation (with its last observation)."""
    obs, _ = env.reset(seed=seed)
    missing = [a for a in env.agents if a not in agents]
    if missing:
        raise KeyError(f"no agent for {', '.join(missing)}")
    actions = {a: agents[a].start(obs[a]) for a in env.agents}
    returns = {a: 0.0 for a in env.agents}
    steps = 0
    terminated_any = truncated_any = False
    while env.agents:
        obs, rewards, terms, truncs, _ = env.step(actions)
        steps += 1
        next_actions = {}
        for a in list(rewards):
            returns[a] += rewards[a]
            if terms.get(a):
                agents[a].end(rewards[a])
                terminated_any = True
            elif truncs.get(a):
                agents[a].end(rewards[a], observation=obs[a])
                truncated_any = True
            else:
                next_actions[a] = agents[a].step(rewards[a], obs[a])
        actions = next_actions
    return ParallelEpisodeResult(returns, steps, terminated_any, truncated_any)


class RLGlueEnvironment:
    """RL-Glue's environment calls over a Gymnasium environment.

    ``env_step`` reports ``terminal`` for a termination *and* for a truncation (RL-Glue has no
    separate time limit); :attr:`truncated` tells them apart, and :attr:`info` keeps the last
    info dict."""

    def __init__(self, env: Any, seed: int | None = None) -> None:
        self.env = env
        self._seed = seed
        self.truncated = False
        self.info: dict[str, Any] = {}

    def env_init(self) -> str:
        """A short task description (RL-Glue's task spec, informally)."""
        return f"observations {self.env.observation_space}; actions {self.env.action_space}"

    def env_start(self) -> Any:
        obs, self.info = self.env.reset(seed=self._seed)
        self._seed = None  # later episodes follow from the first seed
        self.truncated = False
        return obs

    def env_step(self, action: Any) -> tuple[float, Any, bool]:
        obs, reward, terminated, truncated, self.info = self.env.step(action)
        self.truncated = bool(truncated and not terminated)
        return float(reward), obs, bool(terminated or truncated)

    def env_message(self, message: str) -> str:
        return ""

    def env_cleanup(self) -> None:
        self.env.close()
