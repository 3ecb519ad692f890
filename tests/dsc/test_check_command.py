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
        "good": "seed 3\nobject C 0 0 0 0 x0 x0 0\n",
        "warned": "westname W\nobject C 0 0 0 0 x0 x0 0\n",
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
    assert f"{files['binary']}: error: {files['binary']} is a binary file" in out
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
    path.write_text("/*\nobject C 0 0 0 0 x0 x0 0 9 9\n*/\n")
    assert main(["check", str(path)]) == 2
    assert main(["check", "--skip-extra-args", str(path)]) == 0
    assert main(["check", "--block-comments", str(path)]) == 0
    assert "ok (0 entities" in capsys.readouterr().out


def test_no_traceback_from_the_real_command(files) -> None:
    proc = subprocess.run(
        [sys.executable, "-m", "tbsim", "check", str(files["dir"]), str(files["binary"])],
        capture_output=True,
        text=True,
        cwd=REPO,
    )
    assert proc.returncode == 2
    assert "Traceback" not in proc.stdout + proc.stderr
    assert proc.stdout.count(": error: ") == 2
