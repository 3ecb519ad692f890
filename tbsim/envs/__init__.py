"""Gymnasium and PettingZoo environments over the unchanged tbsim kernel (spec ``learning.md`` §6).

Importing this package registers the Gymnasium ids (when Gymnasium is installed: the ``gym``
extra)::

    import gymnasium as gym
    import tbsim.envs                       # or gym.make("tbsim.envs:tbsim/Shooting-v0")
    env = gym.make("tbsim/Shooting-v0")

=================================  ======================================  ====================
id                                 what                                    cap (TimeLimit)
=================================  ======================================  ====================
``tbsim/Shooting-v0``              shooting past a goalie, 19 kicks        200
``tbsim/ShootingContinuous-v0``    same, Box [heading, speed, kick]        200
``tbsim/Interception-v0``          intercepting a ball, 11 headings        600
``tbsim/InterceptionContinuous-v0``  same, Box [heading, speed]            600
``tbsim/Intercept-v0``             the spec's name for Interception-v0     600
``tbsim/SoccerRobot-v0``           one learning robot in any .dsc          none (game length)
``tbsim/SoccerRobotContinuous-v0`` same, Box [heading, speed, kick]        none
=================================  ======================================  ====================

PettingZoo (the ``pettingzoo`` extra): :class:`SoccerParallelEnv` in :mod:`tbsim.envs.team`.

Modules: :mod:`.external` (how actions reach the kernel), :mod:`.session` (one kernel trial),
:mod:`.scenario` (the paper's scenarios), :mod:`.robot` (any .dsc), :mod:`.match` (robots driven
from outside in a soccer scene), :mod:`.soccer_io` (SocSmall sensor observations and soccer action
sets), :mod:`.team` (PettingZoo), :mod:`.runners` (multi-agent runner, RL-Glue facade),
:mod:`.rendering` (rgb_array frames).

The environments drive the unchanged kernel, SocSmallSim and ball physics; a scenario
environment with the native learner's agent plays exactly the episodes of ``tbsim learn`` with
the same seed.
"""

from __future__ import annotations

from typing import Any

from tbsim.envs.external import Command, ExternalAgent, ExternalControl

__all__ = [
    "ENV_IDS",
    "Command",
    "ExternalAgent",
    "ExternalControl",
    "InterceptionEnv",
    "LearningScenarioEnv",
    "ShootingEnv",
    "SoccerParallelEnv",
    "SoccerRobotEnv",
    "register_envs",
]

_SCENARIO = "tbsim.envs.scenario"
_ROBOT = "tbsim.envs.robot"

#: id -> (entry point, kwargs, max_episode_steps)
ENV_IDS: dict[str, tuple[str, dict[str, Any], int | None]] = {
    "tbsim/Shooting-v0": (f"{_SCENARIO}:ShootingEnv", {"max_steps": None}, 200),
    "tbsim/ShootingContinuous-v0": (f"{_SCENARIO}:ShootingEnv",
                                    {"max_steps": None, "continuous": True}, 200),
    "tbsim/Interception-v0": (f"{_SCENARIO}:InterceptionEnv", {"max_steps": None}, 600),
    "tbsim/InterceptionContinuous-v0": (f"{_SCENARIO}:InterceptionEnv",
                                        {"max_steps": None, "continuous": True}, 600),
    "tbsim/Intercept-v0": (f"{_SCENARIO}:InterceptionEnv", {"max_steps": None}, 600),
    "tbsim/SoccerRobot-v0": (f"{_ROBOT}:SoccerRobotEnv", {}, None),
    "tbsim/SoccerRobotContinuous-v0": (f"{_ROBOT}:SoccerRobotEnv", {"continuous": True}, None),
}

_LAZY = {
    "LearningScenarioEnv": _SCENARIO,
    "ShootingEnv": _SCENARIO,
    "InterceptionEnv": _SCENARIO,
    "SoccerRobotEnv": _ROBOT,
    "SoccerParallelEnv": "tbsim.envs.team",
}


def register_envs() -> bool:
    """Register the ids above with Gymnasium (again is harmless); False without Gymnasium."""
    try:
        import gymnasium
    except ImportError:
        return False
    registry = gymnasium.envs.registration.registry
    for env_id, (entry_point, kwargs, cap) in ENV_IDS.items():
        if env_id not in registry:
            gymnasium.register(env_id, entry_point=entry_point, kwargs=dict(kwargs),
                               max_episode_steps=cap)
    return True


def __getattr__(name: str) -> Any:
    module = _LAZY.get(name)
    if module is None:
        raise AttributeError(f"module 'tbsim.envs' has no attribute {name!r}")
    import importlib

    try:
        return getattr(importlib.import_module(module), name)
    except ImportError as exc:
        if exc.name not in ("gymnasium", "pettingzoo"):
            raise
        extra = "pettingzoo" if exc.name == "pettingzoo" else "gym"
        raise ImportError(f"tbsim.envs.{name} needs {exc.name}, which is not installed: "
                          f"pip install 'tbsim[{extra}]'", name=exc.name) from None


register_envs()
