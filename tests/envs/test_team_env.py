"""The PettingZoo parallel environment for team play (spec learning.md §6.4)."""

from __future__ import annotations

import warnings
from pathlib import Path

import pytest

pytest.importorskip("pettingzoo")
from pettingzoo.test import parallel_api_test

from tbsim.envs.team import SoccerParallelEnv
from tbsim.errors import TbsimError


@pytest.mark.parametrize("kwargs", [
    {},
    {"west": 2, "east": 1, "continuous": True, "max_steps": 80},
    {"agents": ["east_4"], "terminate_on_goal": True},
])
def test_parallel_api(kwargs):
    env = SoccerParallelEnv(**kwargs)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        parallel_api_test(env, num_cycles=120)


def test_agents_and_spaces():
    env = SoccerParallelEnv("robocup", west=2, east=0)
    assert env.possible_agents == ["west_0", "west_1"]
    assert env.observation_space("west_0").shape == (31,)
    assert env.action_space("west_1").n == 11
    obs, infos = env.reset(seed=1)
    assert set(obs) == set(infos) == set(env.agents) == {"west_0", "west_1"}
    kinds = [type(c).__name__ for c in env.match.session.world.controllers]
    assert kinds[:2] == ["ExternalControl"] * 2 and "ExternalControl" not in kinds[2:]
    assert env.state().shape == env.state_space.shape == (2 + 4 * 10,)


def test_an_external_control_line_makes_an_agent(tmp_path):
    from tbsim.envs.session import scene_path

    text = Path(scene_path("robocup")).read_text(encoding="latin-1")
    text = text.replace("SocSmallSim SchemaDemo\n\t .5", "SocSmallSim ExternalControl\n\t .5", 1)
    path = tmp_path / "one_external.dsc"
    path.write_text(text, encoding="latin-1")
    env = SoccerParallelEnv(str(path), west=0, east=0)
    assert env.possible_agents == ["east_1"]


def test_episode_end_empties_agents():
    env = SoccerParallelEnv(west=1, east=1, max_steps=5)
    env.reset(seed=0)
    for k in range(5):
        _obs, _rew, term, trunc, _info = env.step({a: 0 for a in env.agents})
    assert all(trunc.values()) and not any(term.values()) and env.agents == []
    with pytest.raises(TbsimError, match="reset"):
        env.step({})


def test_team_rewards_are_zero_sum():
    from tbsim.scenarios.placement import launch_ball, place_ball

    env = SoccerParallelEnv(west=1, east=2, max_steps=50)
    env.reset(seed=0)
    ball = env.match.ball
    place_ball(ball, -1.30, 0.1, 3)
    launch_ball(ball, 0.5, 3.14159)  # into the West goal: East scores
    total = {a: 0.0 for a in env.agents}
    for _ in range(5):
        _, rew, *_ = env.step({a: 0 for a in env.agents})
        for a, r in rew.items():
            total[a] += r
    assert total == {"west_0": -1.0, "east_0": 1.0, "east_1": 1.0}


def test_seeding_gives_identical_episodes():
    def run(seed):
        env = SoccerParallelEnv(west=2, east=2, continuous=True, max_steps=40)
        for a in env.possible_agents:
            env.action_space(a).seed(3)
        obs, _ = env.reset(seed=seed)
        out = [sorted((a, o.tolist()) for a, o in obs.items())]
        while env.agents:
            obs, rew, *_ = env.step({a: env.action_space(a).sample() for a in env.agents})
            out.append(sorted((a, o.tolist(), rew[a]) for a, o in obs.items()))
        out.append(env.reset()[0]["west_0"].tolist())  # next game: seed drawn from seed 'seed'
        return out

    a = run(9)
    assert run(9) == a
    assert run(10) != a


def test_bad_counts():
    with pytest.raises(TbsimError, match="that side has 5 robots"):
        SoccerParallelEnv(west=6)
    with pytest.raises(TbsimError, match="no learning robot"):
        SoccerParallelEnv(west=0, east=0)
