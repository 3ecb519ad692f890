"""``tbsim batch``: rows, determinism across --jobs, resume after a kill, failures and runaways."""

from __future__ import annotations

import csv
import dataclasses
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from tbsim.cli import main

sys.path.insert(0, str(Path(__file__).parent))
from teamkit import ROBOCUP, gate_team_dir, team_dir  # noqa: E402

REPO = Path(__file__).resolve().parents[2]
OUTCOME = ("run", "seed", "west_team", "east_team", "west_score", "east_score", "steps",
           "sim_time_ms", "status", "error", "goals")


def rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def outcome(path):
    return [tuple(r[c] for c in OUTCOME) for r in rows(path)]


def batch(out, *extra):
    return main(["batch", ROBOCUP, "--out", str(out), *extra])


BASIC = ("--west", "BasicTeam", "--east", "BasicTeam", "--timeout", "30000")


def test_same_rows_whatever_jobs(tmp_path, capsys):
    assert batch(tmp_path / "one.csv", "--seeds", "1-4", *BASIC, "--jobs", "1") == 0
    assert batch(tmp_path / "two.csv", "--seeds", "1-4", *BASIC, "--jobs", "2") == 0
    one = outcome(tmp_path / "one.csv")
    assert one == outcome(tmp_path / "two.csv")
    assert [r[1] for r in one] == ["1", "2", "3", "4"]
    assert all(r[8] == "ok" and r[7] == "30000" and r[6] == "601" for r in one)
    assert len({r[10] for r in one}) > 1  # the seeds do make different games
    out = capsys.readouterr().out
    assert "West BasicTeam: mean score" in out and "95% CI" in out
    assert "West wins" in out and "draws" in out


def test_resume_skips_finished_rows_and_cuts_a_torn_line(tmp_path, capsys):
    full = tmp_path / "full.csv"
    assert batch(full, "--seeds", "1-3", *BASIC, "--jobs", "2") == 0
    lines = full.read_text().splitlines(keepends=True)
    assert len(lines) == 4
    killed = tmp_path / "killed.csv"
    killed.write_text(lines[0] + lines[2] + lines[3][: len(lines[3]) // 2])  # seed 2 done, seed 3 torn
    assert batch(killed, "--seeds", "1-3", *BASIC, "--jobs", "2") == 0
    assert outcome(killed) == outcome(full)
    assert rows(killed)[1]["wall_s"] == rows(full)[1]["wall_s"]  # seed 2 was not played again
    assert "1 games were already there" in capsys.readouterr().err
    before = killed.read_text()
    assert batch(killed, "--seeds", "1-3", *BASIC) == 0  # all done: nothing replayed
    assert killed.read_text() == before


def test_sigkill_then_resume(tmp_path):
    """Games of seed ≥ 3 wait on a gate file, so the kill always lands with seeds 1 and 2 written
    and the rest unplayed (no race with a fast machine); the resumed run plays only 3-6."""
    out = tmp_path / "k.csv"
    gate = tmp_path / "gate"
    cmd = [sys.executable, "-P", "-m", "tbsim", "batch", ROBOCUP, "--seeds", "1-6", "--west", "GateTeam",
           "--east", "BasicTeam", "--timeout", "30000", "--path", gate_team_dir(tmp_path, gate),
           "--jobs", "2", "--out", str(out)]
    log = tmp_path / "first-run.log"
    with open(log, "wb") as err:
        proc = subprocess.Popen(cmd, cwd=REPO, start_new_session=True, stdout=subprocess.DEVNULL, stderr=err)
    try:
        deadline = time.monotonic() + 120
        while time.monotonic() < deadline and proc.poll() is None and \
                (not out.exists() or len(out.read_text().splitlines()) < 3):
            time.sleep(0.05)
        assert proc.poll() is None, log.read_text()
    finally:
        os.killpg(proc.pid, signal.SIGKILL)
        proc.wait()
    partial = rows(out)
    assert sorted(r["seed"] for r in partial) == ["1", "2"]  # seeds 3-6 were held at the gate
    gate.write_text("open")
    assert subprocess.run(cmd, cwd=REPO, capture_output=True).returncode == 0
    final = rows(out)
    assert sorted(r["seed"] for r in final) == ["1", "2", "3", "4", "5", "6"]
    assert all(r["status"] == "ok" and r["steps"] == "601" for r in final)  # 30000/50 + 1 (§3.4)
    by_seed = {r["seed"]: r for r in final}
    assert [by_seed[r["seed"]] for r in partial] == partial  # kept as written (wall time too): not replayed


def test_a_raising_team_is_a_failed_row_and_the_batch_goes_on(tmp_path, capsys):
    out = tmp_path / "crash.csv"
    assert batch(out, "--seeds", "1-4", "--west", "CrashTeam", "--east", "BasicTeam",
                 "--timeout", "5000", "--path", team_dir(tmp_path), "--jobs", "2") == 1  # issue 18
    rs = rows(out)
    assert len(rs) == 4
    failed = [r for r in rs if r["status"] == "failed"]
    ok = [r for r in rs if r["status"] == "ok"]
    assert len(failed) == 2 and len(ok) == 2
    for r in failed:
        assert "CrashTeam" in r["error"] and "RuntimeError" in r["error"] and "boom" in r["error"]
        assert "CrashTeam.py:" in r["error"] and "\n" not in r["error"]
        assert r["west_score"] == ""
    assert all(r["steps"] == "101" for r in ok)
    assert "2 failed" in capsys.readouterr().out


def test_wall_limit_kills_a_runaway_game(tmp_path):
    """The limit is generous and the game that ends is 3 steps long, so a loaded machine cannot
    push the finishing game over it; the bound on the whole batch only guards against a hang."""
    out = tmp_path / "runaway.csv"
    t0 = time.monotonic()
    assert batch(out, "--seeds", "1-2", "--west", "RunawayTeam", "--timeout", "100",
                 "--path", team_dir(tmp_path), "--jobs", "2", "--wall-limit", "20") == 1
    assert time.monotonic() - t0 < 300
    statuses = sorted(r["status"] for r in rows(out))
    assert statuses == ["ok", "timeout"]
    stuck = next(r for r in rows(out) if r["status"] == "timeout")
    assert "wall-time limit of 20 s exceeded" in stuck["error"]
    assert float(stuck["wall_s"]) >= 20
    done = next(r for r in rows(out) if r["status"] == "ok")
    assert (done["steps"], done["sim_time_ms"]) == ("3", "100")  # 100/50 + 1 steps (spec §3.4)


@pytest.mark.parametrize("argv, message", [
    (["--seeds", "5-1"], "is empty"),
    (["--seeds", "x"], "expected N"),
    (["--west", "NoSuchTeam"], "unable to find control system class 'NoSuchTeam'"),
    (["--jobs", "0"], "--jobs 0"),
    (["--address", "tcp://localhost:1"], "--address needs"),
    (["--set", "novalue"], "expected KEY=VALUE"),
])
def test_bad_input_is_exit_2_without_traceback(tmp_path, capsys, argv, message):
    assert batch(tmp_path / "x.csv", *argv) == 2
    err = capsys.readouterr().err
    assert message in err and "Traceback" not in err


def test_not_a_results_file_is_refused(tmp_path, capsys):
    out = tmp_path / "other.csv"
    out.write_text("a,b,c\n1,2,3\n")
    assert batch(out, "--timeout", "1000") == 2
    assert "not a tbsim batch results file" in capsys.readouterr().err
    assert out.read_text() == "a,b,c\n1,2,3\n"


def test_missing_file_is_exit_2(tmp_path, capsys):
    assert main(["batch", str(tmp_path / "nope.dsc"), "--out", str(tmp_path / "o.csv")]) == 2


def test_games_the_cluster_lost_are_not_recorded_and_are_retried(tmp_path, monkeypatch, capsys):
    import tbsim.batch.driver as driver

    real = driver.run_prepared

    def lose_seed_two(todo, **kw):
        for r in real(todo, **kw):
            yield dataclasses.replace(r, status="lost", error="dask: worker lost") if r.seed == 2 else r

    out = tmp_path / "lost.csv"
    monkeypatch.setattr(driver, "run_prepared", lose_seed_two)
    assert batch(out, "--seeds", "1-3", *BASIC) == 1
    assert "1 games were lost by the cluster" in capsys.readouterr().err
    assert [r["seed"] for r in rows(out)] == ["1", "3"]
    monkeypatch.setattr(driver, "run_prepared", real)
    assert batch(out, "--seeds", "1-3", *BASIC) == 0
    assert [r["seed"] for r in rows(out)] == ["1", "2", "3"]
