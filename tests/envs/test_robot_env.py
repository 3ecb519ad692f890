"""tbsim/SoccerRobot-v0: one learning robot in any .dsc, observing through its SocSmall sensors."""

from __future__ import annotations

import importlib.util
import warnings
from pathlib import Path

import pytest

gym = pytest.importorskip("gymnasium")
from gymnasium.utils.env_checker import check_env

import tbsim.envs  # noqa: F401
from tbsim.envs import SoccerRobotEnv
from tbsim.envs.soccer_io import SOCCER_ACTIONS
from tbsim.errors import TbsimError
from tbsim.scenarios.placement import launch_ball, place_ball


@pytest.mark.parametrize("env_id", ["tbsim/SoccerRobot-v0", "tbsim/SoccerRobotContinuous-v0"])
def test_check_env(env_id):
    pillow = importlib.util.find_spec("PIL") is not None
    env = gym.make(env_id, max_steps=50, render_mode="rgb_array" if pillow else None)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        check_env(env.unwrapped, skip_render_check=not pillow)


def test_check_env_in_a_scenario_scene():
    env = SoccerRobotEnv("shooting", continuous=True)
    with warnings.catch_warnings():
        warnings.filterwarnings("ignore", message=".*render modes.*")
        check_env(env)


def test_observation_layout_is_the_sensors():
    env = SoccerRobotEnv("robocup", "west_1")
    assert env.observation_space.shape == (13 + 2 * 4 + 2 * 5,)
    assert env.action_space.n == len(SOCCER_ACTIONS) == 11
    obs, _ = env.reset(seed=3)
    robot = env.world.robots[1]
    names = env.observation_names
    ball = robot.get_ball(-1)
    goal = robot.get_opponents_goal(-1)
    assert obs[names.index("x")] == robot.x and obs[names.index("ball_x")] == ball.x
    assert obs[names.index("ball_y")] == ball.y and obs[names.index("opp_goal_x")] == goal.x
    assert obs[names.index("ball_vx")] == 0.0  # no history at an episode's start
    mates = [v.x for v in robot.get_teammates(-1)]
    assert [obs[names.index(f"mate{i}_x")] for i in range(4)] == mates


def test_east_robots_see_the_mirrored_field():
    west = SoccerRobotEnv("robocup", "west_0")
    east = SoccerRobotEnv("robocup", "east_0")
    ow, _ = west.reset(seed=1)
    oe, _ = east.reset(seed=1)
    i = west.observation_names.index("opp_goal_x")
    assert ow[i] > 0 and oe[i] > 0  # both attack towards +x in their own frame
    plain = SoccerRobotEnv("robocup", "east_0", mirror=False)
    op, _ = plain.reset(seed=1)
    assert op[i] < 0 and op[i] == pytest.approx(-oe[i])


def test_the_other_robots_play_their_own_code():
    env = SoccerRobotEnv("robocup", "west_0", max_steps=30)
    env.reset(seed=3)
    controllers = env.world.controllers
    names = [type(c).__name__ for c in controllers]
    assert names[0] == "ExternalControl" and names.count("ExternalControl") == 1
    start = [(r.x, r.y) for r in env.world.robots]
    for _ in range(30):
        env.step(0)  # stop
    moved = [(r.x, r.y) != s for r, s in zip(env.world.robots, start)]
    assert not moved[0] and sum(moved[1:]) >= 5


def test_goal_rewards_by_side():
    for robot, sign in (("west_0", 1.0), ("east_3", -1.0)):
        env = SoccerRobotEnv("robocup", robot, max_steps=100)
        env.reset(seed=2)
        ball = env.world.ball
        place_ball(ball, 1.30, 0.0, 7)
        launch_ball(ball, 0.5, 0.0)  # into the East goal: West scores
        rewards = []
        for _ in range(5):
            _, r, _te, _tr, info = env.step(0)
            rewards.append(r)
        assert rewards.count(0.0) == 4 and sum(rewards) == sign
        assert info["score"] == (1, 0)


def test_terminate_on_goal():
    env = SoccerRobotEnv("robocup", "east_0", terminate_on_goal=True)
    env.reset(seed=2)
    ball = env.world.ball
    place_ball(ball, -1.30, 0.0, 7)
    launch_ball(ball, 0.5, 3.14159)
    for _ in range(5):
        _, r, te, tr, info = env.step(0)
        if te:
            break
    assert te and not tr and r == 1.0 and info["goal"] == "east"


def test_seeding_gives_identical_episodes():
    def run(seed):
        env = SoccerRobotEnv("robocup", "west_2", continuous=True, max_steps=60)
        env.action_space.seed(0)
        out = []
        for e in range(2):
            obs, _ = env.reset(seed=seed if e == 0 else None)
            out.append(obs.tolist())
            while True:
                obs, r, te, tr, _ = env.step(env.action_space.sample())
                out.append((obs.tolist(), r))
                if te or tr:
                    break
        return out

    a = run(5)
    assert run(5) == a
    assert run(6) != a


def test_referee_scene_gives_the_scenarios_episodes():
    env = SoccerRobotEnv("interception")
    env.reset(seed=0)
    steps = 0
    while True:
        _, r, te, tr, info = env.step(9)  # drive at the ball
        steps += 1
        if te or tr:
            break
    assert te and info["outcome"] == "intercept" and r == 0.0
    _, info = env.reset()
    assert info["episode_index"] == 1


def test_bad_robot_names():
    with pytest.raises(TbsimError, match="no robot 'west_7'"):
        SoccerRobotEnv("robocup", "west_7")
    with pytest.raises(TbsimError, match="not a robot line"):
        SoccerRobotEnv("robocup", 0)


def test_teams_from_a_path_directory(tmp_path):
    from tbsim.envs.session import scene_path

    (tmp_path / "Spinner.py").write_text(
        "from tbsim.kernel.control import OK, ControlSystem\n\n"
        "class Spinner(ControlSystem):\n"
        "    robot_kind = 'SocSmall'\n\n"
        "    def step(self):\n"
        "        self.robot.set_steer_heading(-1, self.robot.st + 1.0)\n"
        "        self.robot.set_speed(-1, 0.0)\n"
        "        return OK\n", encoding="utf-8")
    text = Path(scene_path("robocup")).read_text(encoding="latin-1")
    scene = tmp_path / "spin.dsc"
    scene.write_text(text.replace("SchemaDemo", "Spinner"), encoding="latin-1")
    with pytest.raises(TbsimError, match="Spinner"):
        SoccerRobotEnv(str(scene)).reset(seed=0)
    env = SoccerRobotEnv(str(scene), paths=[str(tmp_path)], max_steps=3)
    env.reset(seed=0)
    assert [type(c).__name__ for c in env.world.controllers][5:] == ["Spinner"] * 5
