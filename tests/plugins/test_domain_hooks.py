"""The domains' hooks, called directly: what `tbsim run` prints and `tbsim batch` records comes
from them, never from a domain special case in the command line or the kernel."""

from __future__ import annotations

from pathlib import Path

import pytest

import tbsim
from tbsim.errors import TbsimError
from tbsim.forage import builtins as forage
from tbsim.plugins import make_plugin_manager
from tbsim.soccer import builtins as soccer

ROOT = Path(__file__).resolve().parents[2]
STOCK = ROOT / "descriptions" / "robocup.dsc"

#: the stock game's report (Java: 2:0, goals at 384.1 s and 538.8 s)
STOCK_REPORT = {"west": 2, "east": 0, "goals": [[384100, 1, 0], [538800, 2, 0]]}


def test_soccer_prints_each_goal_as_teambots_then_the_score():
    assert soccer.tbsim_report_lines(STOCK_REPORT) == ["1 0", "2 0", "West 2 - 0 East"]
    assert soccer.tbsim_report_lines({"forage": {}}) is None


def test_soccer_sums_a_games_trials_for_the_batch_row():
    second = {"west": 0, "east": 1, "goals": [[100, 0, 1]]}
    assert soccer.tbsim_game_result([STOCK_REPORT, second]) == {
        "west_score": 2, "east_score": 1,
        "goals": ((384100, 1, 0), (538800, 2, 0), (100, 0, 1))}
    assert soccer.tbsim_game_result([{"forage": {}}]) is None


def test_forage_summarises_its_ledger():
    report = {"forage": {"picked_up": {"AttractorSim": 1, "SquiggleBallSim": 1},
                         "delivered": {"AttractorSim": 1}, "remaining": {}}}
    assert forage.tbsim_report_lines(report) == [
        "picked up 2 (1 AttractorSim, 1 SquiggleBallSim); delivered 1 (1 AttractorSim); remaining 0"]
    assert forage.tbsim_report_lines(STOCK_REPORT) is None


def test_a_plugin_adds_its_own_summary_lines_and_the_run_command_prints_them():
    from tbsim.commands.run import summary_lines

    class Counter:
        @tbsim.plugins.hookimpl
        def tbsim_report_lines(self, report):  # type: ignore[no-untyped-def]
            return [f"steps seen by my domain: {report['west'] + report['east']}"]

    pm = make_plugin_manager([Counter()])
    result = tbsim.RunResult("x.dsc", 3, "fast", [tbsim.TrialResult(0, 11, 500, dict(STOCK_REPORT))])
    assert summary_lines(result, pm.hook) == [
        "1 0", "2 0", "West 2 - 0 East", "steps seen by my domain: 2",
        f"trial 1: 11 steps, 500 ms simulated (seed 3, fast math, {tbsim.build()})"]


def test_the_soccer_world_check_runs_through_the_hook(tmp_path):
    no_ball = tmp_path / "noball.dsc"
    no_ball.write_text("timeout 1000\n"
                       "robot EDU.gatech.cc.is.abstractrobot.SocSmallSim BasicTeam -0.5 0 0 x0 x0 1\n")
    with pytest.raises(TbsimError) as info:
        tbsim.Kernel(tbsim.load(no_ball)).start_trial()
    assert "need a ball" in info.value.message and info.value.pos.line == 2
    kernel = tbsim.Kernel(tbsim.load(STOCK))
    world = kernel.start_trial()
    assert world.ball is world.objects[5]  # the stock file's GolfBallNoiseSim, set by the hook
