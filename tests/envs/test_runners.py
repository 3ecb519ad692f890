"""The agent/environment adapters of spec §6.2–6.4: RL-Glue facade, multi-agent runner."""

from __future__ import annotations

import pytest

pytest.importorskip("gymnasium")

from tbsim.envs import InterceptionEnv
from tbsim.envs.runners import RLGlueEnvironment, run_parallel_episode


class Constant:
    """An agent that always takes one action and records the calls it gets."""

    def __init__(self, action):
        self.action = action
        self.calls = []

    def start(self, obs):
        self.calls.append("start")
        return self.action

    def step(self, reward, obs):
        self.calls.append("step")
        return self.action

    def end(self, reward, observation=None):
        self.calls.append("end" if observation is None else "end-truncated")


def test_rl_glue_facade():
    glue = RLGlueEnvironment(InterceptionEnv(), seed=0)
    assert "Discrete(11)" in glue.env_init()
    obs = glue.env_start()
    assert obs.shape == (4,)
    steps = 0
    while True:
        r, obs, terminal = glue.env_step(5)  # chase
        steps += 1
        if terminal:
            break
    assert r == 0.0 and not glue.truncated and glue.info["event"] == "intercept"
    glue2 = RLGlueEnvironment(InterceptionEnv(max_steps=3), seed=0)
    glue2.env_start()
    assert [glue2.env_step(0)[2] for _ in range(3)] == [False, False, True]
    assert glue2.truncated
    glue.env_cleanup()


def test_parallel_runner_calls_start_step_end():
    pytest.importorskip("pettingzoo")
    from tbsim.envs.team import SoccerParallelEnv

    env = SoccerParallelEnv(west=1, east=1, max_steps=4)
    agents = {"west_0": Constant(9), "east_0": Constant(0)}
    result = run_parallel_episode(env, agents, seed=1)
    assert result.steps == 4 and result.truncated and not result.terminated
    for agent in agents.values():
        assert agent.calls == ["start", "step", "step", "step", "end-truncated"]
    with pytest.raises(KeyError, match="east_0"):
        run_parallel_episode(env, {"west_0": Constant(0)}, seed=1)
