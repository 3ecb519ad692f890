"""Every subcommand against every class of bad input, through the real entry point (``python -m
tbsim`` in a subprocess): the exit status, ``FILE:LINE:COL`` where the input has a position, the
offending line with a caret under the column, and never a traceback of tbsim's own frames.

Classes of bad input: files (missing, a directory, a syntax error, an unknown class), options
(malformed values, out-of-range counts), ``--set`` values a control system refuses, weights files
(missing, not an .npz) and output paths (under a regular file, in a missing directory).
"""

from __future__ import annotations

import os
import re
import subprocess
import sys
from dataclasses import dataclass
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
SHOOTING = REPO / "descriptions" / "shooting.dsc"
ROBOCUP = REPO / "descriptions" / "robocup.dsc"
#: the robot line of shooting.dsc that names the learning controller (column 50: its class)
SHOOTER_LINE = "robot EDU.gatech.cc.is.abstractrobot.SocSmallSim LearningShooter -0.5 0 0 xEAEA00 xFFFFFF 1"
UNKNOWN_LINE = "object EDU.gatech.cc.is.simulation.NoSuchBall 0 0 0 0.02 x0 x0 3"
CUT_LINE = "dictionary load_weights results/run000.npz"
CUT_LINE_NO = len(SHOOTING.read_text(encoding="latin-1").splitlines()) + 1
UNKNOWN_TEAM_LINE = "robot EDU.gatech.cc.is.abstractrobot.SocSmallSim NoSuchTeam -1 0 0 x0 x0 1"


@dataclass(frozen=True)
class Case:
    """``argv`` with ``{tmp}``, ``{shooting}`` and ``{robocup}`` filled in; ``where``: the
    expected ``FILE:LINE:COL`` (a file name relative to {tmp} or the shipped scene), or None for
    input with no position; ``line``: the source line the excerpt must show; ``says``: words the
    message must contain."""

    argv: tuple[str, ...]
    where: tuple[str, int, int] | None
    says: str
    line: str | None = None
    status: int = 2
    stream: str = "stderr"


_FILE_COMMANDS = {
    "check": ("check", "{f}"),
    "run": ("run", "{f}"),
    "snapshot": ("snapshot", "{f}", "{tmp}/out.svg"),
    "batch": ("batch", "{f}", "--out", "{tmp}/b.csv"),
    "tournament": ("tournament", "{f}", "--teams", "BasicTeam,GoToBall", "--out", "{tmp}/t.csv"),
    "learn": ("learn", "{f}", "--out", "{tmp}/learn"),
    "view": ("view", "{f}"),
}


def _file_cases() -> dict[str, Case]:
    cases = {}
    for name, argv in _FILE_COMMANDS.items():
        stream = "stdout" if name == "check" else "stderr"  # check reports verdicts on stdout

        def with_file(f: str, argv: tuple[str, ...] = argv) -> tuple[str, ...]:
            return tuple(a.replace("{f}", f) for a in argv)

        cases[f"{name}-missing-file"] = Case(with_file("{tmp}/nope.dsc"), None, "nope.dsc", stream=stream)
        if name != "check":  # check reports a directory's own verdict
            cases[f"{name}-directory"] = Case(with_file("{tmp}/adir"), None, "adir", stream=stream)
        cases[f"{name}-syntax-error"] = Case(with_file("{tmp}/syntax.dsc"), ("syntax.dsc", 1, 1),
                                             "bounds: argument 4 (top) is missing", "bounds 1 2 3",
                                             stream=stream)
        if name != "view":  # view opens its window before resolving classes
            # (an object class: batch and tournament replace the teams, never the objects)
            cases[f"{name}-unknown-class"] = Case(with_file("{tmp}/unknown.dsc"), ("unknown.dsc", 2, 1),
                                                  "unable to find simulated object class", UNKNOWN_LINE,
                                                  stream=stream)
    return cases


CASES: dict[str, Case] = {
    **_file_cases(),
    "run-unknown-team": Case(("run", "{tmp}/team.dsc"), ("team.dsc", 2, 50),
                             "unable to find control system class 'NoSuchTeam'", UNKNOWN_TEAM_LINE),
    "batch-unknown-team": Case(("batch", "{tmp}/team.dsc", "--out", "{tmp}/b.csv"), ("team.dsc", 2, 50),
                               "unable to find control system class 'NoSuchTeam'", UNKNOWN_TEAM_LINE),
    # scenes that cannot run headless
    "run-zero-timestep": Case(("run", "{tmp}/zero.dsc"), ("zero.dsc", 1, 1), "timestep is 0 ms", "timestep 0"),
    "run-no-timeout": Case(("run", "{tmp}/notimeout.dsc"), ("notimeout.dsc", 1, 1), "no timeout"),
    "run-timeout-0": Case(("run", "{tmp}/timeout0.dsc"), ("timeout0.dsc", 2, 1),
                          "timeout 0: a timeout that is not positive means no end", "timeout 0"),
    # options
    "run-timeout-not-a-number": Case(("run", "{robocup}", "--timeout", "x"), None, "invalid int value"),
    "run-set-without-equals": Case(("run", "{robocup}", "--set", "noequals"), None, "expected KEY=VALUE"),
    "batch-empty-seed-range": Case(("batch", "{robocup}", "--seeds", "5-1", "--out", "{tmp}/b.csv"), None,
                                   "the range 5-1 is empty"),
    "batch-zero-jobs": Case(("batch", "{robocup}", "--jobs", "0", "--out", "{tmp}/b.csv"), None,
                            "--jobs 0: must be at least 1"),
    "tournament-one-team": Case(("tournament", "{robocup}", "--teams", "BasicTeam", "--out", "{tmp}/t.csv"),
                                None, "needs at least two teams"),
    "learn-zero-runs": Case(("learn", "{shooting}", "--runs", "0", "--out", "{tmp}/l"), None,
                            "--runs must be at least 1"),
    "experiment-zero-jobs": Case(("experiment", "paper", "--jobs", "0", "--out", "{tmp}/e"), None,
                                 "--jobs 0: must be at least 1"),
    # --set values a control system refuses: a --set has no position in a file, so the message
    # names the --set (the option check refuses it before the world is built)
    "run-set-alpha-x": Case(("run", "{shooting}", "--set", "alpha=x"), None,
                            "error: --set alpha=x: value 'x': expected a number (LearningShooter reads alpha"),
    "snapshot-set-alpha-x": Case(("snapshot", "{shooting}", "{tmp}/s.svg", "--set", "alpha=x"),
                                 None, "error: --set alpha=x: value 'x': expected a number"),
    "batch-set-alpha-x": Case(("batch", "{shooting}", "--seeds", "1", "--timeout", "100", "--set",
                               "alpha=x", "--out", "{tmp}/bs.csv"), None,
                              "error: --set alpha=x: value 'x': expected a number (LearningShooter reads alpha"),
    "tournament-set-alpha-x": Case(("tournament", "{shooting}", "--teams", "LearningShooter,BasicTeam",
                                    "--seeds", "1", "--timeout", "100", "--set", "alpha=x",
                                    "--out", "{tmp}/ts.csv"), None,
                                   "error: --set alpha=x: value 'x': expected a number"),
    "run-dictionary-path-cut-by-a-comment": Case(
        ("run", "{tmp}/cutpath.dsc"), ("cutpath.dsc", CUT_LINE_NO, 25),
        "cannot load these weights: results: no such file (a / starts a comment in a .dsc file",
        CUT_LINE),
    "learn-set-alpha-x": Case(("learn", "{shooting}", "--set", "alpha=x", "--out", "{tmp}/l"),
                              None, "error: --set alpha=x: value 'x': expected a number (LearningShooter reads alpha"),
    # weights
    "run-missing-weights": Case(("run", "{shooting}", "--set", "load_weights={tmp}/nonexistent.npz"),
                                None, "cannot load these weights: {tmp}/nonexistent.npz: no such file"),
    "run-weights-not-npz": Case(("run", "{shooting}", "--set", "load_weights={tmp}/garbage.npz"),
                                None, "garbage.npz: not an .npz file (not a zip archive: corrupt or truncated?)"),
    "learn-missing-weights": Case(("learn", "{shooting}", "--set", "load_weights={tmp}/nonexistent.npz",
                                   "--out", "{tmp}/l"), None, "no such file"),
    # output paths
    "batch-out-under-a-file": Case(("batch", "{robocup}", "--seeds", "1", "--timeout", "100", "--out",
                                    "{tmp}/afile/x.csv"), None, "cannot write"),
    "tournament-out-under-a-file": Case(("tournament", "{robocup}", "--seeds", "1", "--timeout", "100",
                                         "--teams", "BasicTeam,GoToBall", "--out", "{tmp}/afile/x.csv"),
                                        None, "cannot write"),
    "learn-out-is-a-file": Case(("learn", "{shooting}", "--episodes", "1", "--out", "{tmp}/afile"), None,
                                "afile"),
    "snapshot-out-under-a-file": Case(("snapshot", "{robocup}", "{tmp}/afile/x.svg"), None, "afile/x.svg"),
    "snapshot-out-in-a-missing-dir": Case(("snapshot", "{robocup}", "{tmp}/nodir/x.svg"), None, "nodir/x.svg"),
    "run-frames-into-a-file": Case(("run", "{robocup}", "--timeout", "100", "--frames", "{tmp}/afile"), None,
                                   "afile"),
    "run-record-under-a-file": Case(("run", "{robocup}", "--timeout", "100", "--record", "{tmp}/afile/x.gif"),
                                    None, "--record"),
    "experiment-out-is-a-file": Case(("experiment", "paper", "--only", "nothing", "--out", "{tmp}/afile"),
                                     None, "afile"),
}


@pytest.fixture
def inputs(tmp_path: Path) -> Path:
    (tmp_path / "adir").mkdir()
    (tmp_path / "afile").write_text("not a directory\n")
    (tmp_path / "garbage.npz").write_bytes(b"garbage")
    (tmp_path / "syntax.dsc").write_text("bounds 1 2 3\n")
    robots = [f"robot EDU.gatech.cc.is.abstractrobot.SocSmallSim BasicTeam {x} 0 0 x0 x0 {v}" for x, v in
              ((-1, 1), (1, 2))]
    (tmp_path / "unknown.dsc").write_text("\n".join(["timeout 100", UNKNOWN_LINE, *robots, ""]))
    (tmp_path / "team.dsc").write_text("\n".join(["timeout 100", UNKNOWN_TEAM_LINE, robots[1], ""]))
    (tmp_path / "zero.dsc").write_text("timestep 0\ntimeout 100\n")
    (tmp_path / "notimeout.dsc").write_text("bounds -1 1 -1 1\n")
    (tmp_path / "timeout0.dsc").write_text("bounds -1 1 -1 1\ntimeout 0\n")
    # a "/" starts a comment (TeamBots' tokenizer): the unquoted path is read as "results"
    (tmp_path / "cutpath.dsc").write_text(SHOOTING.read_text(encoding="latin-1") + CUT_LINE + "\n",
                                          encoding="latin-1")
    return tmp_path


@pytest.mark.parametrize("name", list(CASES))
def test_bad_input(name: str, inputs: Path) -> None:
    case = CASES[name]
    fill = {"{tmp}": str(inputs), "{shooting}": str(SHOOTING), "{robocup}": str(ROBOCUP)}
    argv = []
    for a in case.argv:
        for k, v in fill.items():
            a = a.replace(k, v)
        argv.append(a)
    env = {k: v for k, v in os.environ.items() if k != "DISPLAY"}  # view must fail before any window
    env["PYTHONPATH"] = str(REPO) + os.pathsep + env.get("PYTHONPATH", "")
    proc = subprocess.run([sys.executable, "-P", "-m", "tbsim", *argv], capture_output=True, text=True,
                          cwd=inputs, env=env, timeout=300)
    report = proc.stdout if case.stream == "stdout" else proc.stderr
    assert proc.returncode == case.status, (proc.returncode, proc.stderr)
    assert "Traceback" not in proc.stderr and "Traceback" not in proc.stdout, proc.stderr
    assert case.says.replace("{tmp}", str(inputs)) in report, report
    lines = report.splitlines()
    if case.where is None:
        assert not re.search(r":\d+:\d+: error", report), report
        return
    file, line, col = case.where
    path = SHOOTING if file == "shooting.dsc" else inputs / file
    first = next(i for i, ln in enumerate(lines) if ": error: " in ln)
    assert lines[first].startswith(f"{path}:{line}:{col}: error: "), report
    if case.line is None:
        assert first + 1 == len(lines) or not lines[first + 1].startswith("  "), report
    else:
        assert lines[first + 1] == "  " + case.line, report
        assert lines[first + 2] == "  " + " " * (col - 1) + "^", report


def test_batch_warns_once_about_an_option_nothing_reads(inputs: Path) -> None:
    """A misspelt --set key in a batch: one warning with a did-you-mean, and the games still play
    (nothing a user wrote is silently dropped, and nothing stops for a key a class may not declare)."""
    done = subprocess.run(
        [sys.executable, "-P", "-m", "tbsim", "batch", str(SHOOTING), "--seeds", "1-2", "--timeout", "100",
         "--set", "alpah=0.1", "--out", str(inputs / "typo.csv")],
        capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr
    assert done.stderr.count("nothing in this scene reads the option 'alpah'; did you mean 'alpha'?") == 1
