"""``tbsim experiment paper`` killed mid-run and started again finishes with the files of an
uninterrupted run, byte for byte (TIMING.md aside), and shows progress lines on stderr."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from paperkit import tmp_env

ONLY = "fig6,ext_fig11,sens_*"


def _command(out: Path, *extra: str) -> list[str]:
    return [sys.executable, "-P", "-m", "tbsim", "experiment", "paper", "--profile", "smoke",
            "--only", ONLY, "--jobs", "2", "--out", str(out), *extra]


def _files(root: Path) -> dict[str, bytes]:
    return {str(p.relative_to(root)): p.read_bytes() for p in sorted(root.rglob("*"))
            if p.is_file() and p.name != "TIMING.md"}


def _complete_runs(root: Path) -> int:
    return len(list(root.glob("configs/*/runs/run*.json")))


@pytest.fixture(scope="module")
def whole(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """An uninterrupted run."""
    out = tmp_path_factory.mktemp("whole")
    done = subprocess.run(_command(out), env=tmp_env(), capture_output=True, text=True,
                          timeout=600)
    assert done.returncode == 0, done.stderr
    assert "progress: " in done.stderr and "ETA" in done.stderr  # lines, not a bar: no terminal
    report = (out / "REPORT.md").read_text()
    assert "## Sensitivity study" in report and "## Extension" in report
    assert (out / "sensitivity.csv").exists() and (out / "extension_claims.csv").exists()
    return out


def _sigint_as_in_a_terminal() -> None:
    """A job started in the background by a non-interactive shell (as CI may start this suite)
    inherits SIGINT ignored, and Python then never raises KeyboardInterrupt; a terminal's
    foreground job has SIGINT at its default, which is what the Ctrl-C case needs."""
    signal.signal(signal.SIGINT, signal.SIG_DFL)


@pytest.mark.parametrize("sig", [signal.SIGKILL, signal.SIGINT])
def test_killed_experiment_resumes_to_the_uninterrupted_result(whole: Path, tmp_path: Path,
                                                               sig: int) -> None:
    cut = tmp_path / "cut"
    n_runs = _complete_runs(whole)
    proc = subprocess.Popen(_command(cut), env=tmp_env(), stdout=subprocess.DEVNULL,
                            stderr=subprocess.DEVNULL, start_new_session=True,
                            preexec_fn=_sigint_as_in_a_terminal)
    deadline = time.monotonic() + 300
    while _complete_runs(cut) < 1 and proc.poll() is None and time.monotonic() < deadline:
        time.sleep(0.02)
    # The whole job is frozen first, so that "some runs done, not all" is a fact when the signal
    # is sent, however fast the runs are and however loaded the machine is.
    os.killpg(proc.pid, signal.SIGSTOP)
    assert proc.poll() is None, "the run finished before it could be interrupted"
    assert 0 < _complete_runs(cut) < n_runs, "no run or every run done before the interruption"
    os.killpg(proc.pid, sig)  # the whole job, as a terminal's Ctrl-C or a kill of the job does
    os.killpg(proc.pid, signal.SIGCONT)
    proc.wait(timeout=60)
    assert proc.returncode == (130 if sig == signal.SIGINT else -sig)  # "tbsim: interrupted"
    assert 0 < _complete_runs(cut) < n_runs
    again = subprocess.run(_command(cut, "--quiet"), env=tmp_env(), capture_output=True,
                           text=True, timeout=600)
    assert again.returncode == 0, again.stderr
    assert "progress: " not in again.stderr  # --quiet
    timing = (cut / "TIMING.md").read_text()
    assert f"{n_runs} runs" in timing
    a, b = _files(whole), _files(cut)
    assert sorted(a) == sorted(b)
    assert [k for k in a if a[k] != b[k]] == []


def test_the_same_command_on_a_dask_cluster_gives_the_same_files(whole: Path,
                                                                 tmp_path: Path) -> None:
    """--backend dask (a local cluster) spreads the runs over dask workers: same results."""
    pytest.importorskip("distributed", reason="dask[distributed] not installed (a test extra)")
    out = tmp_path / "dask"
    done = subprocess.run(_command(out, "--backend", "dask", "--quiet"), env=tmp_env(),
                          capture_output=True, text=True, timeout=600)
    assert done.returncode == 0, done.stderr
    a, b = _files(whole), _files(out)
    assert sorted(a) == sorted(b)
    assert [k for k in a if a[k] != b[k]] == []
