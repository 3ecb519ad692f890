"""The Cye domains as tbsim runs them: names, the command line, reports, seeding."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from tbsim import dsc
from tbsim.cli import main
from tbsim.controllers.cye.gotoball import GoToBall
from tbsim.controllers.soccer.gotoball import GoToBall as SoccerGoToBall
from tbsim.cye.ball import CyeBallNoiseSim
from tbsim.cye.builtins import tbsim_report_lines
from tbsim.cye.robot import SimpleCyeSim
from tbsim.errors import TbsimError
from tbsim.kernel import Kernel
from tbsim.plugins import build_registry, make_plugin_manager

DATA = Path(__file__).parent / "data"
CYE = DATA / "Cye" / "cye.dsc"
CYE_SOCCER = DATA / "CyeSoccer" / "CyeSoccer.dsc"


def test_java_names_and_bare_aliases_are_registered() -> None:
    reg = build_registry()
    for name in ("EDU.cmu.cs.coral.abstractrobot.SimpleCyeSim", "SimpleCyeSim"):
        assert type(reg.lookup("robot", name)()) is SimpleCyeSim
    assert type(reg.lookup("object", "CyeBallNoiseSim")()) is CyeBallNoiseSim
    for name in ("Cye.ControlCye", "ControlCye", "CyeSoccer.GoToBall",
                 "EDU.cmu.cs.coral.abstractrobot.ControlSystemCye", "ControlSystemCye"):
        assert reg.lookup("control", name) is not None


def test_bare_gotoball_is_the_cyesoccer_team_on_a_cye_and_the_soccer_one_on_socsmall() -> None:
    k = Kernel(dsc.load(str(CYE_SOCCER)), timeout=100)
    k.start_trial()
    assert type(k.world.controllers[0]) is GoToBall
    soccer = (
        "bounds -1.47 1.47 -.8625 .8625\nseed 3\ntimestep 50\ntimeout 100\n"
        "object EDU.gatech.cc.is.simulation.GolfBallSim 0 0 0 0.02 xF0B000 x000000 3\n"
        "robot EDU.gatech.cc.is.abstractrobot.SocSmallSim GoToBall -1 0 0 xEAEA00 xFFFFFF 1\n"
    )
    k = Kernel(dsc.parse_text(soccer, "soccer.dsc"), timeout=100)
    k.start_trial()
    assert type(k.world.controllers[0]) is SoccerGoToBall


def test_a_cye_team_on_another_robot_is_a_class_conflict() -> None:
    text = ("bounds -5 5 -5 5\nseed 3\ntimestep 100\n"
            "robot EDU.gatech.cc.is.abstractrobot.SimpleN150Sim ControlCye 0 0 0 x000000 xFF0000 2\n")
    with pytest.raises(TbsimError, match="ControlCye"):
        Kernel(dsc.parse_text(text, "n150.dsc"), timeout=100).start_trial()


@pytest.mark.parametrize("scene", [CYE, CYE_SOCCER], ids=["cye.dsc", "CyeSoccer.dsc"])
def test_the_stock_files_run_from_the_command_line(scene: Path, capsys) -> None:  # type: ignore[no-untyped-def]
    assert main(["run", str(scene), "--timeout", "5000", "--json"]) == 0
    (trial,) = json.loads(capsys.readouterr().out)["trials"]
    assert trial["sim_time_ms"] == 5000
    (robot,) = trial["cye_robots"]
    assert set(robot) == {"id", "x", "y", "heading", "trailer_x", "trailer_y", "trailer_heading",
                          "blocked_steps"}
    if scene is CYE_SOCCER:
        (ball,) = trial["cye_balls"]
        assert ball["id"] == 12 and ball["shot_clock_resets"] == 0 and ball["ball_hits"] == 0


def test_cye_without_a_timeout_needs_one(capsys) -> None:  # type: ignore[no-untyped-def]
    """cye.dsc sets no timeout (TeamBots runs it until closed): headless, tbsim asks for one."""
    assert main(["run", str(CYE)]) == 2
    assert "timeout" in capsys.readouterr().err


def test_report_lines_come_from_the_domain_hook() -> None:
    report = {"cye_robots": [{"id": 13, "x": 4.25, "y": 1.5, "heading": 5.39, "trailer_x": 4.2,
                              "trailer_y": 1.5, "trailer_heading": 0.77, "blocked_steps": 11}],
              "cye_balls": [{"id": 12, "x": 4.3, "y": 1.2, "pushes": 14, "ball_hits": 2,
                             "shot_clock_resets": 1}]}
    assert tbsim_report_lines(report) == [
        "Cye 13: at (4.250, 1.500) heading 5.390 rad, 11 moves refused",
        "ball 12: at (4.300, 1.200), pushed 14 times by robots and 2 by balls, 1 shot-clock resets",
    ]
    assert tbsim_report_lines({"west": 1, "east": 0}) is None
    lines = make_plugin_manager(autoload=False).hook.tbsim_report_lines(report=report)
    assert tbsim_report_lines(report) in lines


def _ball_place(seed: int) -> tuple[float, float]:
    k = Kernel(dsc.load(str(CYE_SOCCER)), seed=seed, timeout=100)
    k.start_trial()
    ball = k.world.objects[12]
    return ball.x, ball.y


def test_the_unseeded_draws_follow_the_run_seed() -> None:
    """Java places the ball from the clock; tbsim from the run seed: same seed, same place."""
    a = _ball_place(10)
    assert a == _ball_place(10)
    assert a != _ball_place(11)
    assert -4.0 <= a[0] <= 4.0 and -2.0 <= a[1] <= 2.0


def test_runs_are_deterministic() -> None:
    def run() -> dict:
        return Kernel(dsc.load(str(CYE_SOCCER)), timeout=20000).run().trials[0].report

    assert run() == run()
