"""The dask backend against a local cluster (dask[distributed] is a test extra).

The ray backend has no test here: ray is too heavy for the test extras, and a test that always
skips pins nothing. Its code path is the same ``run_tasks`` contract the dask test checks.
"""

from __future__ import annotations

import csv
import sys
from pathlib import Path

import pytest

from tbsim.batch.executors import run_tasks
from tbsim.cli import main

sys.path.insert(0, str(Path(__file__).parent))
from teamkit import ROBOCUP  # noqa: E402

BACKENDS = [
    pytest.param("dask", marks=pytest.mark.skipif(
        __import__("importlib").util.find_spec("distributed") is None,
        reason="dask[distributed] not installed (extra: tbsim[dask])")),
]


@pytest.mark.parametrize("backend", BACKENDS)
def test_failures_and_wall_limit_on_a_local_cluster(backend, tasks_module):
    tasks = [("echo", "a"), ("sleep", 60.0), ("raise", "three is not allowed"), ("echo", "b")]
    out = sorted(run_tasks(tasks_module.mixed, tasks, jobs=2, backend=backend, wall_limit=3),
                 key=lambda o: o.index)
    assert [o.status for o in out] == ["ok", "timeout", "failed", "ok"]
    assert [o.result for o in out] == ["a", None, None, "b"]
    assert "wall-time limit of 3 s exceeded" in out[1].error
    assert out[2].error == "ValueError: three is not allowed"


@pytest.mark.parametrize("backend", BACKENDS)
def test_batch_rows_equal_the_process_backend(backend, tmp_path, capsys):
    common = ["batch", ROBOCUP, "--seeds", "1-3", "--west", "BasicTeam", "--east", "BasicTeam",
              "--timeout", "30000", "--jobs", "2"]
    assert main([*common, "--out", str(tmp_path / "p.csv")]) == 0
    assert main([*common, "--backend", backend, "--out", str(tmp_path / "c.csv")]) == 0

    def outcome(name):
        with open(tmp_path / name, newline="") as f:
            return [{k: v for k, v in r.items() if k != "wall_s"} for r in csv.DictReader(f)]

    assert outcome("c.csv") == outcome("p.csv")
