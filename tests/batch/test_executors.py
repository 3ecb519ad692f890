"""The generic executor: every task gives one outcome, failures and runaways do not stop a batch."""

from __future__ import annotations

import time

import pytest

from tbsim.batch.executors import run_tasks
from tbsim.errors import TbsimError


def _by_index(outcomes):
    return sorted(outcomes, key=lambda o: o.index)


def test_process_backend_returns_every_result(tasks_module):
    out = _by_index(run_tasks(tasks_module.square, range(6), jobs=2))
    assert [o.index for o in out] == list(range(6))
    assert [o.result for o in out] == [0, 1, 4, 9, 16, 25]
    assert all(o.ok and o.error == "" for o in out)


def test_a_raising_task_is_recorded_and_the_rest_go_on(tasks_module):
    out = _by_index(run_tasks(tasks_module.fail_on_three, range(5), jobs=2))
    assert [o.status for o in out] == ["ok", "ok", "ok", "failed", "ok"]
    assert out[3].error == "ValueError: three is not allowed"
    assert "fail_on_three" in out[3].traceback
    assert [o.result for o in out if o.ok] == [0, 1, 2, 4]


def test_wall_limit_kills_a_runaway_task(tasks_module):
    tasks = [(0.0, "a"), (60.0, "runaway"), (0.0, "b"), (0.0, "c")]
    t0 = time.monotonic()
    out = _by_index(run_tasks(tasks_module.sleep_then_echo, tasks, jobs=2, wall_limit=1.5))
    assert time.monotonic() - t0 < 30
    assert [o.status for o in out] == ["ok", "timeout", "ok", "ok"]
    assert "wall-time limit" in out[1].error
    assert 1.4 < out[1].wall_s < 20
    assert [o.result for o in out if o.ok] == ["a", "b", "c"]


def test_a_dying_worker_fails_its_task_only(tasks_module):
    out = _by_index(run_tasks(tasks_module.die_hard, range(4), jobs=1))
    assert [o.status for o in out] == ["ok", "failed", "ok", "ok"]
    assert "exit code 7" in out[1].error


def test_max_tasks_per_worker_gives_fresh_processes(tasks_module):
    out = _by_index(run_tasks(tasks_module.pid_of_worker, range(3), jobs=1, max_tasks_per_worker=1))
    assert len({o.result for o in out}) == 3


def test_inline_backend_and_argument_checks(tasks_module):
    out = list(run_tasks(tasks_module.square, [2, 3], backend="inline"))
    assert [o.result for o in out] == [4, 9]
    with pytest.raises(TbsimError):
        run_tasks(tasks_module.square, [1], backend="mpi")
    with pytest.raises(TbsimError):
        run_tasks(tasks_module.square, [1], backend="inline", wall_limit=1)
    with pytest.raises(TbsimError):
        run_tasks(tasks_module.square, [1], backend="process", address="tcp://x:1")
    with pytest.raises(TypeError):
        run_tasks(lambda x: x, [1])


def test_empty_task_list(tasks_module):
    assert list(run_tasks(tasks_module.square, [], jobs=2)) == []


def test_isolated_child_runs_and_kills(tasks_module):
    """What dask and ray workers run per task when a wall limit is set."""
    from tbsim.batch.executors import remote_call

    ok = remote_call(tasks_module.fail_on_three, 2, 5, 30.0)
    assert (ok.index, ok.status, ok.result) == (5, "ok", 2)
    bad = remote_call(tasks_module.fail_on_three, 3, 6, 30.0)
    assert bad.status == "failed" and "three is not allowed" in bad.error
    slow = remote_call(tasks_module.sleep_then_echo, (60.0, "x"), 7, 1.0)
    assert slow.status == "timeout" and slow.wall_s < 20
