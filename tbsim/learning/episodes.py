"""Running an :class:`~tbsim.learning.agent_base.LinearAgent` on a Gymnasium-style environment
(spec §6.2): ``reset(seed=) -> (obs, info)`` and ``step(a) -> (obs, r, terminated, truncated,
info)``. Terminal transitions call ``agent.end(r)`` (no bootstrap), truncations
``agent.end(r, observation=obs)``.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Protocol

__all__ = ["EpisodeResult", "run_episode", "Environment"]


class Environment(Protocol):
    def reset(self, *, seed: int | None = None) -> tuple[Any, dict[str, Any]]: ...

    def step(self, action: int) -> tuple[Any, float, bool, bool, dict[str, Any]]: ...


@dataclass(frozen=True)
class EpisodeResult:
    """Summary of one episode (log these, not per-step records)."""

    steps: int
    total_reward: float
    terminated: bool
    truncated: bool
    capped: bool  # stopped by run_episode's own max_steps, not by the environment


def run_episode(env: Environment, agent: Any, *, seed: int | None = None,
                max_steps: int | None = None) -> EpisodeResult:
    """One episode of ``agent`` on ``env``.

    ``max_steps`` is a safety cap of the runner (not a time limit of the task): if it binds the
    episode is ended as a truncation and ``capped`` is set; experiments that must never hit it
    (Mountain Car validation) check the flag.
    """
    obs, _info = env.reset(seed=seed)
    action = agent.start(obs)
    total = 0.0
    steps = 0
    while True:
        obs, reward, terminated, truncated, _info = env.step(action)
        steps += 1
        total += reward
        if terminated:
            agent.end(reward)
            return EpisodeResult(steps, total, True, False, False)
        capped = max_steps is not None and steps >= max_steps
        if truncated or capped:
            agent.end(reward, observation=obs)
            return EpisodeResult(steps, total, False, bool(truncated), capped and not truncated)
        action = agent.step(reward, obs)
