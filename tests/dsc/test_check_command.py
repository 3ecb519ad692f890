"""``tbsim check FILE... [--strict] [--json]``: one verdict per file, exit 0 or 2, never a traceback."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

from tbsim.cli import main

REPO = Path(__file__).parents[2]
STOCK = REPO / "descriptions" / "robocup.dsc"


@pytest.fixture
def files(tmp_path: Path) -> dict[str, Path]:
    made = {
        "good": "seed 3\nobject ObstacleSim 0 0 0 0.1 x0 x0 2\n",
        "warned": "westname W\nobject ObstacleSim 0 0 0 0.1 x0 x0 2\n",
        "bad": "seed 3\nrobot A B 1 2 3 x1 x2\n",
        "teams": "TupiTeam2 t070801.TupiTeam2\nTiquiTaca t070802.TiquiTaca",
    }
    out = {}
    for name, text in made.items():
        out[name] = tmp_path / f"{name}.dsc"
        out[name].write_text(text)
    out["binary"] = tmp_path / "binary.dsc"
    out["binary"].write_bytes(b"\x89PNG\x00\x00")
    out["dir"] = tmp_path
    out["missing"] = tmp_path / "missing.dsc"
    return out


def test_ok_file(files, capsys) -> None:
    assert main(["check", str(files["good"]), str(STOCK)]) == 0
    out = capsys.readouterr().out.splitlines()
    assert out == [f"{files['good']}: ok (1 entity)", f"{STOCK}: ok (16 entities)"]


def test_warnings_are_listed_under_the_file(files, capsys) -> None:
    assert main(["check", str(files["warned"])]) == 0
    out = capsys.readouterr().out
    assert out.startswith(f"{files['warned']}: ok (1 entity, 1 warning)\n")
    assert (
        f"{files['warned']}:1:1: warning: westname: a directive of the UCM tournament fork" in out
    )


def test_strict_makes_warnings_fail(files, capsys) -> None:
    assert main(["check", "--strict", str(files["warned"])]) == 2
    assert "error: westname" in capsys.readouterr().out


def test_errors_and_bad_paths_each_get_a_verdict(files, capsys) -> None:
    names = ["good", "bad", "teams", "binary", "dir", "missing"]
    assert main(["check", *(str(files[n]) for n in names)]) == 2
    out = capsys.readouterr().out
    assert f"{files['good']}: ok" in out
    assert f"{files['bad']}:2:1: error: robot: argument 8 (visionclass) is missing" in out
    assert "looks like a tournament team list, not a scene" in out
    assert f"{files['binary']}:1:5: error: a NUL byte: this is a binary file" in out
    assert f"{files['dir']}: error: {files['dir']} is a directory" in out
    assert f"{files['missing']}: error: file not found" in out
    assert "Traceback" not in out


def test_json_output(files, capsys) -> None:
    assert main(["check", "--json", str(STOCK)]) == 0
    data = json.loads(capsys.readouterr().out)
    assert data["ok"] is True and data["settings"]["seed"] == 3
    assert len(data["entities"]) == 16 and data["entities"][5]["seed"] == 8
    assert main(["check", "--json", str(STOCK), str(files["bad"])]) == 2
    both = json.loads(capsys.readouterr().out)
    assert [item["ok"] for item in both] == [True, False]
    assert both[1]["error"].startswith("robot: argument 8") and both[1]["pos"]["line"] == 2


def test_options_reach_the_reader(tmp_path: Path, capsys) -> None:
    path = tmp_path / "x.dsc"
    path.write_text("/*\nobject ObstacleSim 0 0 0 0 x0 x0 0 9 9\n*/\n")
    assert main(["check", str(path)]) == 2
    assert main(["check", "--skip-extra-args", str(path)]) == 0
    assert main(["check", "--block-comments", str(path)]) == 0
    assert "ok (0 entities" in capsys.readouterr().out


def test_no_traceback_from_the_real_command(files) -> None:
    proc = subprocess.run(
        [sys.executable, "-P", "-m", "tbsim", "check", str(files["dir"]), str(files["binary"])],
        capture_output=True,
        text=True,
        cwd=REPO,
    )
    assert proc.returncode == 2
    assert "Traceback" not in proc.stdout + proc.stderr
    assert proc.stdout.count(": error: ") == 2


# -- will it run? every class name resolved, all problems at once --------------------------------
TWO_TEAMS = """seed 3
object GolfBallNoiseSim 0 0 0 0.02 xF0B000 x000000 3
robot SocSmallSim BasicTeem -1.2 0 0 xEAEA00 xFFFFFF 1
robot SocSmallSim BasicTeem -0.5 0 0 xEAEA00 xFFFFFF 1
robot SocSmallSim SchemaDemoo 1.2 0 0 xFF0000 x0000FF 2
object NoSuchObstacle 0 0 0 0.1 x0 x0 2
"""


def test_check_names_every_unknown_class_at_its_line_with_a_suggestion(tmp_path, capsys) -> None:
    path = tmp_path / "two.dsc"
    path.write_text(TWO_TEAMS)
    assert main(["check", str(path)]) == 2
    out = capsys.readouterr().out
    assert out.count(": error: ") == 3
    assert (f"{path}:3:19: error: unable to find control system class 'BasicTeem' (not registered by any "
            "plugin, and not found on a --path directory); did you mean 'BasicTeam', 'BrianTeam'? (also on line 4)") in out
    assert f"{path}:5:19: error: unable to find control system class 'SchemaDemoo'" in out
    assert "did you mean 'SchemaDemo'" in out
    assert f"{path}:6:1: error: unable to find simulated object class 'NoSuchObstacle'" in out
    assert "  robot SocSmallSim SchemaDemoo 1.2 0 0 xFF0000 x0000FF 2\n" + " " * 20 + "^" in out


def test_syntax_only_keeps_the_parse_only_check(tmp_path, capsys) -> None:
    path = tmp_path / "two.dsc"
    path.write_text(TWO_TEAMS)
    assert main(["check", "--syntax-only", str(path)]) == 0
    assert capsys.readouterr().out == f"{path}: ok (5 entities)\n"


def test_check_json_carries_every_finding(tmp_path, capsys) -> None:
    path = tmp_path / "two.dsc"
    path.write_text(TWO_TEAMS)
    assert main(["check", "--json", str(path)]) == 2
    data = json.loads(capsys.readouterr().out)
    assert data["ok"] is False
    assert [(e["pos"]["line"], e["pos"]["col"]) for e in data["errors"]] == [(3, 19), (5, 19), (6, 1)]
    assert "did you mean 'SchemaDemo'" in data["errors"][1]["error"]


def test_check_resolves_path_classes_as_run_does(tmp_path, capsys) -> None:
    teams = tmp_path / "teams"
    teams.mkdir()
    (teams / "Mine.py").write_text(
        "from tbsim.kernel.control import ControlSystem\n"
        "class Mine(ControlSystem):\n    robot_kind = 'SocSmall'\n")
    path = tmp_path / "mine.dsc"
    path.write_text(TWO_TEAMS.replace("BasicTeem", "Mine").replace("SchemaDemoo", "Mine")
                    .replace("object NoSuchObstacle 0 0 0 0.1 x0 x0 2\n", ""))
    assert main(["check", str(path)]) == 2
    assert main(["check", "--path", str(teams), str(path)]) == 0
    assert capsys.readouterr().out.endswith(f"{path}: ok (4 entities)\n")


def test_run_reports_every_unknown_class_before_running(tmp_path, capsys) -> None:
    path = tmp_path / "two.dsc"
    path.write_text(TWO_TEAMS)
    assert main(["run", str(path), "--timeout", "1000"]) == 2
    err = capsys.readouterr().err
    assert err.count(": error: ") == 3
    assert "'BasicTeem'" in err and "'SchemaDemoo'" in err and "'NoSuchObstacle'" in err
