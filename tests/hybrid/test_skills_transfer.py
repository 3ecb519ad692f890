"""Skills that transfer: the drills' adapters read the robot's own sensors, so the same learner
plays in the drill and in a match; ``tbsim learn`` results stay reproducible."""

from __future__ import annotations

import csv
from math import atan2, hypot

import pytest

from tbsim.cli import main
from tbsim.controllers.hybrid.settings import PACKAGED_WEIGHTS
from tbsim.controllers.hybrid.skills import CHASE, SHOOT_CENTRE, load_skill
from tbsim.controllers.learning.adapters import InterceptionAdapter, ShootingAdapter
from tbsim.experiments.team import shipped_description
from tbsim.kernel.context import RunContext
from tbsim.learning import load_agent

from hybridkit import kernel


class _NoWorld:
    """A robot stand-in exposing only sensor calls: an adapter touching anything else fails."""

    def __init__(self, robot) -> None:  # type: ignore[no-untyped-def]
        self._r = robot

    def __getattr__(self, name: str):  # type: ignore[no-untyped-def]
        if not name.startswith("get_"):
            raise AttributeError(f"adapter read robot.{name}, not a sensor")
        return getattr(self._r, name)


def test_adapters_use_only_sensor_calls_and_match_the_spec_definitions() -> None:
    k = kernel(east="BasicTeam", seconds=3)
    k.start_trial()
    k.run_trial(max_steps=30)
    world = k.world
    robot = next(r for r in world.robots if not r.east and r.num == 2)
    shoot = ShootingAdapter(_NoWorld(robot))
    (rbx, rby), (gx, gy), (kx, ky) = shoot.vectors()
    ball = world.ball
    assert (rbx, rby) == pytest.approx((ball.x - robot.x, ball.y - robot.y), abs=1e-12)
    assert (gx, gy) == pytest.approx((robot.goal_x - ball.x, -ball.y), abs=1e-12)
    goalie = min((o for o in world.robots if o.east), key=lambda o: (o.x - robot.goal_x) ** 2 + o.y ** 2)
    assert (kx, ky) == pytest.approx((goalie.x - ball.x, goalie.y - ball.y), abs=1e-9)
    obs, bearing = shoot.observe()
    assert obs[0] == pytest.approx(min(1.5, hypot(gx, gy)))
    assert bearing == pytest.approx(atan2(gy, gx))
    icpt = InterceptionAdapter(_NoWorld(robot))
    icpt.remember()
    obs, bearing = icpt.observe(0.05)
    assert obs[0] == pytest.approx(min(3.2, hypot(ball.x - robot.x, ball.y - robot.y)), abs=1e-12)
    assert bearing == pytest.approx(atan2(ball.y - robot.y, ball.x - robot.x), abs=1e-12)


def _rewards(tmp_path, scenario: str) -> list[str]:  # type: ignore[no-untyped-def]
    out = tmp_path / scenario
    assert main(["learn", shipped_description(f"{scenario}.dsc"), "--episodes", "40", "--runs",
                 "1", "--seed", "5", "--jobs", "1", "--quiet", "--out", str(out)]) == 0
    with open(out / "episodes.csv", newline="") as f:
        return [r["reward"] for r in csv.DictReader(f)]


def test_learn_runs_are_pinned(tmp_path) -> None:  # type: ignore[no-untyped-def]
    """One run of each drill, pinned (the same episodes as before the adapters moved to the
    sensor path: the world-reading adapters gave these rewards bit for bit)."""
    shoot = _rewards(tmp_path, "shooting")
    assert shoot[:12] == ["-83", "-150", "-200", "-26", "-58", "-147", "-23", "-47", "-22",
                          "-148", "-61", "-26"]
    assert sum(float(r) for r in shoot) == -3572.0
    icpt = _rewards(tmp_path, "interception")
    assert icpt[:12] == ["-7.3", "-7.4", "-6.9", "-7.5", "-8.6", "-8.1", "-6.7", "-7.4", "-9.2",
                         "-7", "-7.7", "-7.5"]
    assert sum(float(r) for r in icpt) == pytest.approx(-309.7, abs=1e-9)


def test_packaged_weights_are_tbsim_learn_learners() -> None:
    for scenario, key in (("shooting", "shooter"), ("interception", "interceptor")):
        agent = load_agent(PACKAGED_WEIGHTS[key])
        assert agent.episodes >= 500  # the last stage of the interceptor's curriculum
        skill = load_skill(RunContext(), scenario, PACKAGED_WEIGHTS[key], "scripted")
        assert skill.fallback == (SHOOT_CENTRE if scenario == "shooting" else CHASE)


def test_unseen_states_fall_back_to_the_scripted_action() -> None:
    skill = load_skill(RunContext(), "interception", PACKAGED_WEIGHTS["interceptor"], "scripted")
    far_corner = [3.2, -3.0, 0.6, 3.0]  # never reached in training: every value still 0
    assert skill.action(far_corner) == CHASE and skill.fallbacks == 1
    greedy = load_skill(RunContext(), "interception", PACKAGED_WEIGHTS["interceptor"], "greedy")
    assert greedy.action(far_corner) == 0 and greedy.fallbacks == 0
