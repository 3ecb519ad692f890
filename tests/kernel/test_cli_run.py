"""`tbsim run` / `tbsim snapshot` from the command line: output formats, frames, errors."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
STOCK = ROOT / "descriptions" / "robocup.dsc"


def tbsim(*args, **kw):
    return subprocess.run([sys.executable, "-P", "-m", "tbsim", *map(str, args)], capture_output=True,
                          text=True, cwd=ROOT, **kw)


def test_json_is_exactly_one_object_with_the_documented_keys():
    proc = tbsim("run", STOCK, "--json", "--timeout", "2000", "--fast")
    assert proc.returncode == 0
    data = json.loads(proc.stdout)
    assert proc.stdout.count("\n") == 1
    assert set(data) == {"file", "seed", "math", "trials"} and data["seed"] == 3
    (trial,) = data["trials"]
    assert {"west", "east", "steps", "sim_time_ms", "goals"} <= set(trial)
    assert trial["steps"] == 41 and trial["sim_time_ms"] == 2000


def test_plain_output_prints_goal_lines_then_the_score(tmp_path):
    """The stock game to just past its second goal: Java (stock-teams §10.2, fdlibm run) scores
    West at 384 100 ms and 538 800 ms and ends 2:0, so exactly two goal lines, then the score."""
    proc = tbsim("run", STOCK, "--seed", "3", "--timeout", "540000")
    assert proc.returncode == 0, proc.stderr
    lines = proc.stdout.splitlines()
    assert lines[:3] == ["1 0", "2 0", "West 2 - 0 East"]
    assert lines[3].startswith("trial 1: 10801 steps, 540000 ms simulated (seed 3, exact math")
    assert len(lines) == 4


def test_quiet_prints_nothing():
    proc = tbsim("run", STOCK, "--quiet", "--timeout", "500")
    assert proc.returncode == 0 and proc.stdout == ""


def test_snapshot_and_frames_write_svg(tmp_path):
    out = tmp_path / "kickoff.svg"
    proc = tbsim("snapshot", STOCK, out, "--step", "3")
    assert proc.returncode == 0, proc.stderr
    svg = out.read_text()
    assert svg.startswith("<svg") and svg.count("<polygon") + svg.count("<circle") >= 11  # 10 robots, ball
    frames = tmp_path / "frames"
    proc = tbsim("run", STOCK, "--timeout", "500", "--frames", frames, "--every", "5", "--quiet")
    assert proc.returncode == 0, proc.stderr
    names = sorted(p.name for p in frames.iterdir())
    assert names == ["frame-t01-000000.svg", "frame-t01-000005.svg", "frame-t01-000010.svg"]


def test_bad_input_gets_a_positioned_error_and_status_2(tmp_path):
    bad = tmp_path / "bad.dsc"
    bad.write_text("timeout 100\nrobot EDU.gatech.cc.is.abstractrobot.SocSmallSim NoSuchTeam 0 0 0 x0 x0 1\n")
    proc = tbsim("run", bad)
    assert proc.returncode == 2
    assert proc.stderr.startswith(f"{bad}:2:")
    assert "NoSuchTeam" in proc.stderr and "Traceback" not in proc.stderr
    missing = tbsim("run", tmp_path / "nope.dsc")
    assert missing.returncode == 2 and "Traceback" not in missing.stderr
    zero = tmp_path / "zero.dsc"
    zero.write_text("timestep 0\ntimeout 100\n")
    proc = tbsim("run", zero)
    assert proc.returncode == 2 and "timestep" in proc.stderr


def test_unwritable_output_is_an_error_not_a_traceback(tmp_path):
    proc = tbsim("snapshot", STOCK, tmp_path / "no" / "such" / "dir" / "x.svg")
    assert proc.returncode == 2 and "Traceback" not in proc.stderr
    assert "x.svg" in proc.stderr and "No such file" in proc.stderr
    blocker = tmp_path / "file"
    blocker.write_text("")
    proc = tbsim("run", STOCK, "--timeout", "100", "--frames", blocker / "frames")
    assert proc.returncode == 2 and "Traceback" not in proc.stderr


def test_a_closed_pipe_ends_the_command_quietly():
    """``tbsim check --json ... | head -1``: the reader goes away; no "Broken pipe" error, no
    traceback, and the status of a Unix tool killed by SIGPIPE (128 + 13). The output (far more
    than a pipe holds) cannot all be written before the reader closes."""
    proc = subprocess.Popen([sys.executable, "-P", "-m", "tbsim", "check", "--json", *[str(STOCK)] * 12],
                            cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    proc.stdout.close()
    err = proc.stderr.read()
    assert proc.wait() == 141
    assert err == ""
