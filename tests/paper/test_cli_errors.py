"""User errors of tbsim learn / tbsim experiment: exit status 2 and a message naming the problem."""

from __future__ import annotations

from pathlib import Path

import pytest

from tbsim.cli import main

from paperkit import INTERCEPTION, ROOT

ROBOCUP = str(ROOT / "descriptions" / "robocup.dsc")


def _err(capsys, argv: list[str]) -> str:  # type: ignore[no-untyped-def]
    try:
        rc = main(argv)
    except SystemExit as exc:  # argparse
        rc = exc.code
    assert rc == 2
    return capsys.readouterr().err


def test_unknown_algorithm(capsys, tmp_path) -> None:  # type: ignore[no-untyped-def]
    err = _err(capsys, ["learn", INTERCEPTION, "--algorithm", "dqn", "--out", str(tmp_path)])
    assert "invalid choice: 'dqn'" in err


@pytest.mark.parametrize("argv, text", [
    (["--set", "alpha=fast"], "--set alpha=fast: value 'fast': expected a number "
                              "(LearningInterceptor reads alpha as float in [0, inf])"),
    (["--gamma", "1.5"], "--gamma 1.5: value '1.5': expected a number in [0, 1] "
                         "(LearningInterceptor reads gamma as float in [0, 1])"),
    (["--set", "traces=sticky"], "--set traces=sticky: value 'sticky': expected one of accumulating"),
    (["--algorithm", "true-online", "--traces", "replacing"], "dutch traces only"),
    (["--set", "max_steps=0"], "--set max_steps=0: value '0': expected an integer >= 1 "
                               "(tbsim.scenarios.InterceptionReferee reads max_steps as int"),
    (["--runs", "0"], "--runs must be at least 1"),
    (["--episodes", "0"], "--episodes must be at least 1"),
])
def test_bad_values(capsys, tmp_path, argv, text) -> None:  # type: ignore[no-untyped-def]
    base = [] if argv[0] == "--episodes" else ["--episodes", "2"]
    err = _err(capsys, ["learn", INTERCEPTION, *base, "--out", str(tmp_path), *argv])
    assert "error:" in err and text in err


def test_missing_file_and_non_learning_scenario(capsys, tmp_path) -> None:  # type: ignore[no-untyped-def]
    assert "no such scenario file" in _err(capsys, ["learn", str(tmp_path / "nope.dsc"),
                                                   "--out", str(tmp_path)])
    assert "not a learning scenario" in _err(capsys, ["learn", ROBOCUP, "--out", str(tmp_path)])


def test_other_configuration_in_out_dir(capsys, tmp_path) -> None:  # type: ignore[no-untyped-def]
    out = str(tmp_path / "o")
    assert main(["learn", INTERCEPTION, "--episodes", "2", "--quiet", "--out", out]) == 0
    err = _err(capsys, ["learn", INTERCEPTION, "--episodes", "2", "--alpha", "0.5", "--out", out])
    assert "holds results of a different configuration" in err and "--overwrite" in err
    assert main(["learn", INTERCEPTION, "--episodes", "2", "--alpha", "0.5", "--quiet",
                 "--overwrite", "--out", out]) == 0
    assert "alpha" in Path(out, "episodes.csv").read_text().splitlines()[0]


def test_experiment_errors(capsys, tmp_path) -> None:  # type: ignore[no-untyped-def]
    assert "unknown experiment" in _err(capsys, ["experiment", "paper", "--only", "fig99",
                                                 "--out", str(tmp_path)])
    assert "invalid choice" in _err(capsys, ["experiment", "paper", "--profile", "huge",
                                             "--out", str(tmp_path)])
    assert "expected one of near" in _err(capsys, ["experiment", "paper", "--set",
                                                   "geometry=sideways", "--out", str(tmp_path)])
    assert "interception.KEY" in _err(capsys, ["experiment", "paper", "--set", "speed=1",
                                               "--out", str(tmp_path)])
