"""Helpers for the learning-scenario tests: build a scenario's kernel with options."""

from __future__ import annotations

import os
from pathlib import Path

from tbsim import dsc
from tbsim.kernel import Kernel
from tbsim.scenarios import find_referee

ROOT = Path(__file__).resolve().parents[2]
SHOOTING = str(ROOT / "descriptions" / "shooting.dsc")
INTERCEPTION = str(ROOT / "descriptions" / "interception.dsc")


def start(path: str, seed: int = 1, **options: object):  # type: ignore[no-untyped-def]
    """(kernel, world, referee) with the first episode placed and every controller configured."""
    kernel = Kernel(dsc.load(path), seed=seed, timeout=0, trials=1,
                    options={k: str(v) for k, v in options.items()})
    world = kernel.start_trial()
    return kernel, world, find_referee(world)


def run_episodes(path: str, n: int, seed: int = 1, **options: object):  # type: ignore[no-untyped-def]
    kernel, world, ref = start(path, seed, episodes=n, **options)
    kernel.run_trial()
    return ref.records


def fix_action(controller, action: int) -> None:  # type: ignore[no-untyped-def]
    """Make a learning controller always choose ``action`` (its agent still steps)."""
    agent = controller.agent
    s0, s1 = agent.start, agent.step
    agent.start = lambda obs, action_=None, **kw: (s0(obs, action=action), action)[1]
    agent.step = lambda r, obs, **kw: (s1(r, obs, action=action, **{k: v for k, v in kw.items()
                                                                     if k != "action"}), action)[1]


def tmp_env() -> dict[str, str]:
    env = dict(os.environ)
    env["PYTHONPATH"] = str(ROOT) + os.pathsep + env.get("PYTHONPATH", "")
    return env
