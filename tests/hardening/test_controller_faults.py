"""Faulty control systems end the run with exit status 1 and a message naming the robot, the
control system, the method and the step; never a traceback of tbsim, never a hang (issue 18)."""

from __future__ import annotations

import pytest

from faults import cli, cli_process, scene_with

CASES = {
    # class: what the message must say
    "HugeHeading": "AngleError in step() at step 0 (t = 0 ms): angle 1e+17: TeamBots' normalising loop",
    "InfHeading": "AngleError in step() at step 0 (t = 0 ms): angle -inf",
    "NaNHeading": "AngleError in step() at step 0 (t = 0 ms): heading NaN",
    "NaNSpeed": "ValueError in step() at step 0 (t = 0 ms): speed NaN",
    "Banana": "step() returned 'banana'; it must return OK (0), ERROR (1) or DONE (2)",
    "ReturnsNone": "step() returned None",
    "Exit7": "SystemExit in step() at step 0 (t = 0 ms): 7",
    "ExitInConfigure": "SystemExit in configure(): 3",
    "BadStr": "raised Odd in step() at step 0 (t = 0 ms): <str() of this Odd raised RuntimeError>",
}


@pytest.mark.parametrize("team", sorted(CASES))
def test_a_faulty_control_system_is_a_named_exit_1(tmp_path, team):
    path = scene_with(tmp_path, team)
    status, out, err = cli("run", str(path), "--path", str(tmp_path))
    assert status == 1, err
    first = err.splitlines()[0]
    assert first.startswith(f"{path}:6:50: error: control system {team} of robot 2 raised ")
    assert CASES[team] in first
    # the traceback shown is the team's own code only (or none, for a bad return value)
    assert "tbsim/kernel" not in err and "error: error:" not in err


def test_run_wall_limit_stops_a_sleeping_controller(tmp_path):
    path = scene_with(tmp_path, "Sleepy", timeout=600000)
    proc = cli_process("run", str(path), "--path", str(tmp_path), "--wall-limit", "5")
    assert proc.returncode == 1
    assert proc.stderr.strip() == (
        "error: the run went past --wall-limit 5 s at step 2 (t = 100 ms), in step() of control"
        " system Sleepy of robot 2")


def test_run_wall_limit_ends_even_a_controller_that_catches_everything(tmp_path):
    path = scene_with(tmp_path, "Stubborn", timeout=600000)
    proc = cli_process("run", str(path), "--path", str(tmp_path), "--wall-limit", "5")
    assert proc.returncode == 1
    assert "went past --wall-limit 5 s and did not stop; ending the process" in proc.stderr
    assert "Traceback" not in proc.stderr


@pytest.mark.parametrize("value", ["0", "-1", "nan"])
def test_run_wall_limit_must_be_positive(tmp_path, value):
    path = scene_with(tmp_path, "ControlSystemSS")
    status, _, err = cli("run", str(path), f"--wall-limit={value}")
    assert status == 2 and "--wall-limit" in err and "must be a positive number" in err


def test_a_run_within_its_wall_limit_is_unchanged(tmp_path):
    path = scene_with(tmp_path, "ControlSystemSS")
    plain = cli("run", str(path), "--json")
    limited = cli("run", str(path), "--json", "--wall-limit", "600")
    assert plain == limited and plain[0] == 0


def test_batch_exits_1_when_every_game_failed(tmp_path):
    path = scene_with(tmp_path, "Banana")
    status, out, err = cli("batch", str(path), "--path", str(tmp_path), "--seeds", "1-2",
                           "--jobs", "1", "--no-progress", "--out", str(tmp_path / "b.csv"))
    assert status == 1
    assert "2 games: 0 ok, 2 failed" in out
    assert "error: 2 of 2 games failed or went past the wall limit" in err
