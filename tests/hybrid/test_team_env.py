"""The PettingZoo team environment fields the hybrid team on one side."""

from __future__ import annotations

import warnings

import pytest

pytest.importorskip("pettingzoo")
from pettingzoo.test import parallel_api_test

from tbsim.envs.team import SoccerParallelEnv


def test_agents_against_the_hybrid_team() -> None:
    env = SoccerParallelEnv(west=5, east=0, east_team="HybridTeam", max_steps=60)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        parallel_api_test(env, num_cycles=60)
    env.reset(seed=3)
    kinds = [type(c).__name__ for c in env.match.session.world.controllers]
    assert kinds == ["ExternalControl"] * 5 + ["HybridTeam"] * 5


def test_shipped_hybrid_description() -> None:
    env = SoccerParallelEnv("hybrid", west=5, east=0, max_steps=20)
    obs, _ = env.reset(seed=1)
    assert sorted(obs) == [f"west_{i}" for i in range(5)]
    while env.agents:
        env.step({a: 0 for a in env.agents})
    kinds = [type(c).__name__ for c in env.match.session.world.controllers]
    assert kinds[5:] == ["HybridTeam"] * 5
