"""Bad input: exit status 2, a position when the file is the cause, and nothing wrapped or
silently accepted (issue 18)."""

from __future__ import annotations

import pytest

from faults import ROOT, SCENE, cli, scene_with, write_team

SHOOTING = ROOT / "descriptions" / "shooting.dsc"


@pytest.mark.parametrize("seed", ["18446744073709551617", "9223372036854775808", "-9223372036854775809"])
def test_seeds_outside_a_java_long_are_refused_not_wrapped(tmp_path, seed):
    path = scene_with(tmp_path, "ControlSystemSS")
    status, _, err = cli("run", str(path), "--seed", seed)
    assert status == 2 and f"seed {seed} is out of range: a seed is a Java long" in err
    status, _, err = cli("batch", str(path), "--seeds", seed, "--out", str(tmp_path / "b.csv"))
    assert status == 2 and "a seed is a Java long" in err


def test_the_largest_java_long_seed_is_accepted(tmp_path):
    path = scene_with(tmp_path, "ControlSystemSS")
    status, out, _ = cli("run", str(path), "--seed", "9223372036854775807", "--json")
    assert status == 0 and '"seed": 9223372036854775807' in out


def test_negative_trials_are_refused_on_the_command_line_as_in_a_file(tmp_path):
    path = scene_with(tmp_path, "ControlSystemSS")
    status, _, err = cli("run", str(path), "--trials", "-1")
    assert status == 2 and "--trials -1: the number of trials must not be negative" in err
    assert cli("run", str(path), "--trials", "0")[0] == 0  # as `trials 0` in a file: one trial


def test_a_missing_timeout_is_reported_at_the_file(tmp_path):
    path = tmp_path / "nt.dsc"
    path.write_text(SCENE.format(west="ControlSystemSS", timeout=1).replace("timeout 1\n", ""))
    status, _, err = cli("run", str(path))
    assert status == 2
    assert err.startswith(f"{path}:1:1: error: the scene sets no timeout")


def test_timeout_0_is_reported_at_its_statement(tmp_path):
    path = scene_with(tmp_path, "ControlSystemSS", timeout=0)
    status, _, err = cli("run", str(path))
    assert status == 2
    assert err.startswith(f"{path}:2:1: error: timeout 0: a timeout that is not positive")
    status, _, err = cli("run", str(path), "--timeout", "-5")
    assert status == 2 and "--timeout -5: must be positive" in err


def test_an_infinite_coordinate_is_refused_with_its_position(tmp_path):
    path = tmp_path / "inf.dsc"
    text = SCENE.format(west="ControlSystemSS", timeout=1000)
    path.write_text(text.replace("GolfBallNoiseSim 0 0", "GolfBallNoiseSim " + "9" * 400 + " 0"))
    status, _, err = cli("run", str(path))
    assert status == 2
    assert err.startswith(f"{path}:5:53: error: object: argument 2 (x) {'9' * 400} is too large")


def test_a_dictionary_option_error_points_at_its_line(tmp_path):
    path = tmp_path / "opt.dsc"
    lines = SHOOTING.read_text(encoding="latin-1").splitlines(keepends=True)
    line = next(i for i, t in enumerate(lines) if t.startswith("dictionary alpha "))
    lines[line] = "dictionary alpha banana\n"
    path.write_text("".join(lines), encoding="latin-1")
    status, _, err = cli("run", str(path), "--timeout", "500")
    assert status == 2
    assert err.startswith(f"{path}:{line + 1}:1: error: option alpha='banana' (LearningShooter):"
                          " expected a number\n  dictionary alpha banana\n")
    assert "Traceback" not in err and err.count("error:") == 1


def test_a_set_option_error_names_the_set(tmp_path):
    status, _, err = cli("run", str(SHOOTING), "--timeout", "500", "--set", "epsilon=lots")
    assert status == 2
    assert err.strip() == ("error: --set epsilon=lots: option epsilon='lots' (LearningShooter):"
                           " expected a number")


def test_an_unknown_west_team_is_reported_at_the_option(tmp_path):
    path = scene_with(tmp_path, "ControlSystemSS")
    status, _, err = cli("batch", str(path), "--seeds", "1", "--west", "Nope",
                         "--out", str(tmp_path / "b.csv"))
    assert status == 2
    assert err.startswith("error: --west Nope: unable to find control system class 'Nope'")


@pytest.mark.parametrize("line, col, what", [
    ("object Banana 0 0 0 0.02 xF0B000 x000000 3", 1, "simulated object"),
    ("robot Banana ControlSystemSS -0.5 0 0 xEAEA00 xFFFFFF 1", 1, "robot"),
])
@pytest.mark.parametrize("command", ["run", "check"])
def test_a_control_system_on_an_object_or_robot_line_is_a_class_conflict(tmp_path, line, col, what, command):
    write_team(tmp_path, "Banana")
    path = tmp_path / "conflict.dsc"
    path.write_text(SCENE.format(west="ControlSystemSS", timeout=1000) + line + "\n")
    status, out, err = cli(command, str(path), "--path", str(tmp_path))
    assert status == 2
    assert (f"{path}:8:{col}: error: class conflict for 'Banana': the class found on a --path"
            f" directory is a control system, not a {what}") in out + err
    assert "Traceback" not in out + err
