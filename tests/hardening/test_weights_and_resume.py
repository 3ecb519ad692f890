"""``--set load_weights=FILE`` and ``tbsim learn`` resume validate what they read (issue 18)."""

from __future__ import annotations

import csv
import json
import shutil
import zipfile

import numpy as np
import pytest

from tbsim.experiments.results import valid_rows

from faults import ROOT, cli

SHOOTING = str(ROOT / "descriptions" / "shooting.dsc")
LEARN = ("learn", SHOOTING, "--algorithm", "sarsa", "--episodes", "6", "--runs", "1", "--seed", "1",
         "--checkpoint-every", "2", "--quiet")


@pytest.fixture(scope="module")
def learned(tmp_path_factory):
    out = tmp_path_factory.mktemp("learned") / "out"
    status, _, err = cli(*LEARN, "--out", str(out))
    assert status == 0, err
    return out


@pytest.fixture(scope="module")
def bad_weights(learned, tmp_path_factory):
    d = tmp_path_factory.mktemp("weights")
    good = learned / "runs" / "run000.npz"
    data = good.read_bytes()
    (d / "truncated.npz").write_bytes(data[: len(data) // 2])
    (d / "garbage.npz").write_bytes(b"not a zip " * 100)
    (d / "empty.npz").write_bytes(b"")
    (d / "a-directory.npz").mkdir()
    arrays = dict(np.load(good))
    np.savez(d / "shape.npz", **{**arrays, "weights": np.zeros((3, 5))})
    np.savez(d / "future.npz", **{**arrays, "format_version": np.array(99)})
    np.savez(d / "nan.npz", **{**arrays, "weights": np.full_like(arrays["weights"], np.nan)})
    w = arrays["weights"].copy()
    w[3, 7] = np.inf
    np.savez(d / "inf.npz", **{**arrays, "weights": w})
    # 300 MB of zeros compress to a few hundred KB: refused from the .npy header, never inflated
    np.savez_compressed(d / "huge.npz", **{**arrays, "weights": np.zeros((19, 2_000_000))})
    return d


CASES = {
    "truncated": "not an .npz file (not a zip archive: corrupt or truncated?)",
    "garbage": "not an .npz file (not a zip archive: corrupt or truncated?)",
    "empty": "the file is empty",
    "a-directory": "is a directory, not a saved agent",
    "missing": "no such file",
    "shape": "weights are float64[3, 5], expected float64[19, 78408] (checked before reading them)",
    "future": "file format version 99 is newer than the supported version 1",
    "nan": "1,489,752 of the 1,489,752 weights are NaN or infinite (a diverged run?); refusing to act on them",
    "inf": "1 of the 1,489,752 weights are NaN or infinite (a diverged run?); refusing to act on them",
    "huge": "weights are float64[19, 2000000], expected float64[19, 78408] (checked before reading them)",
}


@pytest.mark.parametrize("name", sorted(CASES))
def test_every_bad_weights_file_is_one_clear_input_error(bad_weights, name):
    path = bad_weights / f"{name}.npz"
    status, _, err = cli("run", SHOOTING, "--timeout", "500", "--set", f"load_weights={path}",
                         "--set", "learning=false", "--quiet")
    assert status == 2
    assert err.strip() == f"error: --set load_weights={path}: cannot load these weights: {path}: {CASES[name]}"


def test_the_huge_array_is_refused_before_it_is_inflated(bad_weights):
    with zipfile.ZipFile(bad_weights / "huge.npz") as zf:
        declared = zf.getinfo("weights.npy").file_size
    assert declared > 300_000_000 and (bad_weights / "huge.npz").stat().st_size < 5_000_000


def test_an_empty_load_weights_is_an_error_not_ignored():
    status, _, err = cli("run", SHOOTING, "--timeout", "500", "--set", "load_weights=", "--quiet")
    assert status == 2 and "option load_weights='' (LearningShooter): expected a file name" in err


def test_good_weights_still_load(learned):
    status, out, err = cli("run", SHOOTING, "--timeout", "500", "--quiet", "--set",
                           f"load_weights={learned / 'runs' / 'run000.npz'}", "--set", "learning=false")
    assert status == 0, err


def _rows(path):
    with open(path, newline="", encoding="utf-8") as f:
        return list(csv.reader(f))


def test_resume_drops_a_torn_row_and_recomputes_it(learned, tmp_path):
    out = tmp_path / "out"
    shutil.copytree(learned, out)
    run_csv = out / "runs" / "run000.csv"
    run_csv.write_bytes(run_csv.read_bytes()[:-20])  # the last row torn, as by a lost write
    (out / "runs" / "run000.json").unlink()  # the run had not been marked done
    (out / "episodes.csv").unlink()
    status, _, err = cli(*LEARN, "--out", str(out))
    assert status == 0, err
    assert _rows(out / "episodes.csv") == _rows(learned / "episodes.csv")


def test_a_complete_run_whose_rows_were_lost_is_played_again(learned, tmp_path):
    out = tmp_path / "out"
    shutil.copytree(learned, out)
    run_csv = out / "runs" / "run000.csv"
    lines = run_csv.read_text().splitlines(keepends=True)
    run_csv.write_text("".join(lines[:3]))  # the checkpoint and state say 6 episodes
    status, _, err = cli(*LEARN, "--out", str(out))
    assert status == 0, err
    assert _rows(out / "episodes.csv") == _rows(learned / "episodes.csv")


def test_valid_rows_counts_whole_rows_in_order(tmp_path):
    path = tmp_path / "r.csv"
    path.write_text("run,episode,x\n0,0,a\n0,1,b\n0,3,c\n")
    assert valid_rows(str(path), ["run", "episode", "x"], 0) == 2
    path.write_text("run,episode,x\n0,0,a\n0,1")
    assert valid_rows(str(path), ["run", "episode", "x"], 0) == 1
    assert valid_rows(str(path), ["run", "episode", "y"], 0) == 0


@pytest.mark.parametrize("content, why", [
    ("[]", "(a JSON list, not an object)"),
    ("{bad", "(Expecting property name enclosed in double quotes"),
])
def test_a_damaged_manifest_is_named(learned, tmp_path, content, why):
    out = tmp_path / "out"
    shutil.copytree(learned, out)
    (out / "manifest.json").write_text(content)
    status, _, err = cli(*LEARN, "--out", str(out))
    assert status == 2
    assert err.startswith(f"error: {out / 'manifest.json'}: not a valid tbsim learn manifest {why}")
    status, _, err = cli(*LEARN, "--out", str(out), "--overwrite")
    assert status == 0, err
    assert json.loads((out / "manifest.json").read_text())["episodes"] == 6


def test_a_damaged_run_state_is_named(learned, tmp_path):
    out = tmp_path / "out"
    shutil.copytree(learned, out)
    (out / "runs" / "run000.json").write_text("zzz")
    status, _, err = cli(*LEARN, "--out", str(out))
    assert status == 2
    assert err.startswith(f"error: {out / 'runs' / 'run000.json'}: not a valid run state")
    assert "delete it to play that run again" in err
