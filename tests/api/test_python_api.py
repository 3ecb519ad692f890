"""The public Python API (README, "Python API"): what a notebook user calls, without the CLI.

Facts it is checked against: the stock game's score and goal times (README, Java's reference game:
AIKHomoG v SchemaDemo, seed 3, 2:0 with goals at 384.1 s and 538.8 s), and the CLI's own output
for the same run (the CLI is built on this API, so both must say the same).
"""

from __future__ import annotations

import dataclasses
import json
import subprocess
import sys
from pathlib import Path

import pytest

import tbsim
from tbsim.errors import TbsimError

ROOT = Path(__file__).resolve().parents[2]
STOCK = ROOT / "descriptions" / "robocup.dsc"


def test_load_gives_the_scene_and_keeps_warnings_for_the_caller():
    scene = tbsim.load(STOCK)
    assert scene.settings.seed == 3 and len(scene.robots) == 10
    assert isinstance(scene.warnings, tuple)


def test_run_plays_the_stock_game_as_java_does():
    result = tbsim.run(STOCK)
    assert isinstance(result, tbsim.RunResult) and dataclasses.is_dataclass(result)
    (trial,) = result.trials
    assert (trial.report["west"], trial.report["east"]) == (2, 0)
    assert [g[0] for g in trial.report["goals"]] == [384100, 538800]
    assert trial.steps == 12001
    data = json.loads(result.to_json())
    assert data["seed"] == 3 and data["math"] == "exact" and data["trials"][0]["west"] == 2


def test_a_kernel_steps_then_runs_to_the_end_of_the_same_game():
    kernel = tbsim.Kernel(str(STOCK), timeout=30000)
    assert kernel.step() is False  # builds trial 0 and runs its first step
    assert kernel.steps == 1 and kernel.world is not None
    stepped = kernel.run()
    assert stepped.trials[0].steps == 601
    whole = tbsim.run(STOCK, timeout=30000)
    assert stepped.trials[0].to_json() == whole.trials[0].to_json()


def test_run_takes_the_cli_settings_as_keywords_and_matches_the_cli(tmp_path):
    result = tbsim.run(STOCK, seed=5, timeout=20000, west="BasicTeam", east="BasicTeam",
                       math="fast", options={"unused": True})
    proc = subprocess.run([sys.executable, "-P", "-m", "tbsim", "run", str(STOCK), "--json", "--seed", "5",
                           "--timeout", "20000", "--fast", "--set", "unused=true"],
                          capture_output=True, text=True, cwd=ROOT)
    assert proc.returncode == 0, proc.stderr
    cli = json.loads(proc.stdout)
    assert result.seed == cli["seed"] == 5 and result.math == "fast"
    # the CLI kept the file's teams (AIKHomoG v SchemaDemo), the API call replaced them
    assert [t["steps"] for t in cli["trials"]] == [t.steps for t in result.trials] == [401]
    scene = tbsim.load(STOCK)
    same_teams = tbsim.run(scene, seed=5, timeout=20000, math="fast")
    assert same_teams.to_json_dict()["trials"] == cli["trials"]


def test_errors_are_tbsim_errors_with_a_position(tmp_path):
    bad = tmp_path / "bad.dsc"
    bad.write_text("timeout 100\nrobot EDU.gatech.cc.is.abstractrobot.SocSmallSim NoSuchTeam 0 0 0 x0 x0 1\n")
    with pytest.raises(TbsimError) as info:
        tbsim.run(bad)
    assert info.value.pos.line == 2 and "NoSuchTeam" in info.value.message


def test_the_error_excerpt_comes_from_the_parsed_text_not_the_file(tmp_path):
    path = tmp_path / "scene.dsc"
    path.write_text("timeout 100\n\nobject NoSuchThing 0 0 0 0.1 x0 x0 2\n")
    scene = tbsim.load(path)
    path.write_text("changed on disk after parsing\n" * 5)
    with pytest.raises(TbsimError) as info:
        tbsim.Kernel(scene).start_trial()
    assert info.value.pos.line == 3
    assert "object NoSuchThing 0 0 0 0.1 x0 x0 2" in info.value.format()


def test_the_api_names_are_exported():
    for name in ("load", "run", "make_kernel", "Kernel", "RunContext", "RunResult", "TrialResult"):
        assert name in tbsim.__all__ and getattr(tbsim, name) is not None
    with pytest.raises(AttributeError):
        tbsim.no_such_name  # noqa: B018


def test_an_option_of_the_wrong_type_is_refused_before_anything_runs():
    """As ``--set alpha=x`` on the command line: the class that declares alpha says what it wants."""
    shooting = ROOT / "descriptions" / "shooting.dsc"
    with pytest.raises(TbsimError, match=r"option alpha=x: value 'x': expected a number "
                                         r"\(LearningShooter reads alpha"):
        tbsim.make_kernel(shooting, options={"alpha": "x"})
    tbsim.make_kernel(shooting, options={"alpha": 0.1})  # a number is fine, as a float or a string
