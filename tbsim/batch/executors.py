"""Run many independent tasks in parallel: local processes, a dask cluster or a ray cluster.

This layer knows nothing about soccer; ``tbsim batch``, ``tbsim tournament`` and the learning
experiments all use it. The one entry point is::

    from tbsim.batch.executors import run_tasks

    for outcome in run_tasks(fn, tasks, jobs=2, backend="process", wall_limit=60.0):
        outcome.index     # position of the task in ``tasks``
        outcome.status    # "ok", "failed" (fn raised, or its process died), "timeout",
                          # or "lost" (dask/ray lost it: worker/scheduler failure, environment)
        outcome.result    # fn(task) when ok, else None
        outcome.error     # one-paragraph error text when not ok ("" when ok)
        outcome.traceback # full traceback text when fn raised ("" otherwise)
        outcome.wall_s    # wall-clock seconds the task took (to the kill, for a timeout)

Contract:

* ``fn`` is a **module-level** function (picklable by reference) taking one task; tasks and
  results must be picklable. ``fn`` is sent once to each worker, each task once to a worker.
* Outcomes are yielded **as tasks finish** (not in task order): sort by ``index`` if order
  matters. Every task yields exactly one outcome; ``fn`` raising never stops the other tasks.
* ``jobs``: worker processes (default: the CPUs this process may use); for ``address`` clusters
  it only sizes a local cluster that is started here.
* ``backend``:

  - ``"process"`` (default, no server): a pool of worker processes started with the ``spawn``
    context, so a task never sees state inherited from the parent; workers are reused for
    ``max_tasks_per_worker`` tasks (default: unlimited) and replaced when they die.
  - ``"dask"``: ``dask.distributed``; connects to the scheduler at ``address`` or starts a
    ``LocalCluster`` of ``jobs`` single-threaded worker processes (closed at the end).
  - ``"ray"``: connects to ``address`` (e.g. ``"auto"`` or ``"ray://head:10001"``) or starts a
    local ray with ``jobs`` CPUs (shut down at the end). dask and ray are imported only here.
  - ``"inline"``: run in this process, one task after another (debugging, profiling); it cannot
    enforce a wall limit and refuses one.

* ``wall_limit`` (seconds): a task running longer is **killed** (its process: the process
  backend kills the worker and starts a fresh one; dask and ray run each task in a child
  process of the worker and kill that) and reported with status ``"timeout"``.
* Stopping the iteration early (``break``, Ctrl-C, an exception in the consumer) stops the
  workers: nothing keeps running behind the caller's back. Workers ignore SIGINT (the parent
  decides) and, on Linux, die with their parent even if the parent is SIGKILLed.

User-facing problems (an unknown backend, a missing extra, an unreachable cluster) raise
:class:`tbsim.errors.TbsimError`; a non-picklable ``fn`` raises ``TypeError``.
"""

from __future__ import annotations

import collections
import logging
import multiprocessing
import os
import pickle
import signal
import subprocess
import sys
import time
import traceback as tb_module
from collections.abc import Callable, Iterable, Iterator
from dataclasses import dataclass
from multiprocessing.connection import wait as wait_for
from typing import Any

from tbsim.errors import TbsimError

BACKENDS = ("process", "dask", "ray", "inline")

#: statuses an outcome can have: the task ran (ok), raised or killed its process (failed), ran
#: past the wall limit (timeout), or the cluster lost it before it could say (lost: a worker or
#: the scheduler failed, or could not unpickle the task: not the task's fault, worth a retry)
OK, FAILED, TIMEOUT, LOST = "ok", "failed", "timeout", "lost"


@dataclass(frozen=True)
class TaskOutcome:
    """What became of one task: its index, status, result or error, and wall time."""

    index: int
    status: str
    result: Any = None
    error: str = ""
    traceback: str = ""
    wall_s: float = 0.0

    @property
    def ok(self) -> bool:
        return self.status == OK


def default_jobs() -> int:
    """The number of CPUs this process may run on (affinity-aware)."""
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except (AttributeError, OSError):
        return max(1, os.cpu_count() or 1)


def describe_exception(exc: BaseException) -> str:
    """Error text for an outcome: a TbsimError's own formatting, else ``Type: message``."""
    if isinstance(exc, TbsimError):
        return exc.format()
    text = str(exc)
    return f"{type(exc).__name__}: {text}" if text else type(exc).__name__


def call_guarded(fn: Callable[[Any], Any], task: Any, index: int) -> TaskOutcome:
    """Call ``fn(task)`` here and turn whatever happens into a TaskOutcome."""
    t0 = time.perf_counter()
    try:
        result = fn(task)
    except BaseException as exc:  # noqa: BLE001 - a task's failure is data, not a crash
        if isinstance(exc, KeyboardInterrupt) and multiprocessing.parent_process() is None:
            raise
        return TaskOutcome(index, FAILED, None, describe_exception(exc),
                           tb_module.format_exc(), time.perf_counter() - t0)
    return TaskOutcome(index, OK, result, "", "", time.perf_counter() - t0)


def run_tasks(
    fn: Callable[[Any], Any],
    tasks: Iterable[Any],
    *,
    jobs: int | None = None,
    backend: str = "process",
    address: str | None = None,
    wall_limit: float | None = None,
    max_tasks_per_worker: int | None = None,
) -> Iterator[TaskOutcome]:
    """Run ``fn`` on every task; yield one :class:`TaskOutcome` per task as each finishes.

    See the module docstring for the contract. Arguments are checked here, before the first
    outcome is asked for, so a bad backend fails at the call.
    """
    if backend not in BACKENDS:
        raise TbsimError(f"unknown backend {backend!r}; choose one of {', '.join(BACKENDS)}")
    if jobs is not None and jobs < 1:
        raise TbsimError(f"jobs must be at least 1 (got {jobs})")
    if wall_limit is not None and not wall_limit > 0:
        raise TbsimError(f"the wall-time limit must be positive (got {wall_limit})")
    if wall_limit is not None and backend == "inline":
        raise TbsimError("the inline backend cannot enforce a wall-time limit; use backend 'process'")
    if address is not None and backend in ("process", "inline"):
        raise TbsimError(f"--address needs backend dask or ray (the {backend} backend has no server)")
    try:
        pickle.dumps(fn)
    except Exception as exc:
        raise TypeError(f"run_tasks needs a module-level (picklable) function, not {fn!r}: {exc}") from exc
    task_list = list(tasks)
    n_jobs = jobs or default_jobs()
    if backend == "inline":
        return (call_guarded(fn, t, i) for i, t in enumerate(task_list))
    if backend == "process":
        return _process_outcomes(fn, task_list, n_jobs, wall_limit, max_tasks_per_worker)
    if backend == "dask":
        return _dask_outcomes(fn, task_list, n_jobs, address, wall_limit)
    return _ray_outcomes(fn, task_list, n_jobs, address, wall_limit)


# -- process backend ------------------------------------------------------------------------

def _die_with_parent() -> None:
    """On Linux, ask the kernel to SIGKILL this worker when its parent dies (even by SIGKILL)."""
    if not sys.platform.startswith("linux"):
        return
    try:
        import ctypes

        libc = ctypes.CDLL(None, use_errno=True)
        libc.prctl(1, int(signal.SIGKILL))  # PR_SET_PDEATHSIG
        if os.getppid() == 1:  # the parent died before we asked
            os._exit(1)
    except (OSError, AttributeError):
        pass


def _worker_main(conn: Any, fn: Callable[[Any], Any]) -> None:
    """A pool worker: say ready, then run (index, task) messages until told to stop."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    _die_with_parent()
    conn.send(("ready",))
    while True:
        try:
            msg = conn.recv()
        except (EOFError, OSError):
            return
        if msg is None:
            return
        index, task = msg
        outcome = call_guarded(fn, task, index)
        try:
            conn.send(("done", outcome))
        except (EOFError, OSError, BrokenPipeError):
            return
        except Exception as exc:  # the result could not be pickled
            conn.send(("done", TaskOutcome(index, FAILED, None,
                                           f"the result could not be sent back: {describe_exception(exc)}",
                                           "", outcome.wall_s)))


class _Worker:
    def __init__(self, ctx: Any, fn: Callable[[Any], Any]) -> None:
        self.conn, child = ctx.Pipe(duplex=True)
        self.proc = ctx.Process(target=_worker_main, args=(child, fn), daemon=True,
                                name="tbsim-batch-worker")
        self.proc.start()
        child.close()
        self.ready = False
        self.index: int | None = None  # the task it is running
        self.started = 0.0
        self.tasks_done = 0

    def send(self, index: int, task: Any) -> None:
        self.conn.send((index, task))
        self.index = index
        self.started = time.monotonic()

    def kill(self) -> None:
        if self.proc.is_alive():
            self.proc.kill()
        self.proc.join(5)
        self.conn.close()

    def stop(self) -> None:
        try:
            if self.proc.is_alive() and self.index is None and self.ready:
                self.conn.send(None)
                self.proc.join(2)
        except (OSError, BrokenPipeError):
            pass
        self.kill()


def _process_outcomes(
    fn: Callable[[Any], Any], tasks: list[Any], jobs: int, wall_limit: float | None,
    max_tasks_per_worker: int | None,
) -> Iterator[TaskOutcome]:
    ctx = multiprocessing.get_context("spawn")
    pending = collections.deque(enumerate(tasks))
    workers: list[_Worker] = []
    try:
        workers = [_Worker(ctx, fn) for _ in range(min(jobs, len(tasks)))]
        while pending or any(w.index is not None for w in workers):
            for w in workers:  # hand out work to every ready, idle worker
                while w.ready and w.index is None and pending:
                    index, task = pending.popleft()
                    try:
                        w.send(index, task)
                    except Exception as exc:  # the task could not be pickled
                        yield TaskOutcome(index, FAILED, None,
                                          f"the task could not be sent: {describe_exception(exc)}")
            busy = [w for w in workers if w.index is not None]
            timeout = None
            if wall_limit is not None and busy:
                timeout = max(0.0, min(w.started for w in busy) + wall_limit - time.monotonic())
            waitables = [w.conn for w in workers] + [w.proc.sentinel for w in workers]
            ready = set(wait_for(waitables, timeout))
            now = time.monotonic()
            for i, w in enumerate(workers):
                outcome, replace = None, False
                if w.conn in ready or (w.proc.sentinel in ready and w.conn.poll()):
                    try:
                        msg = w.conn.recv()
                    except (EOFError, OSError):
                        msg = None
                    if msg is None:
                        outcome, replace = _died(w, now), True
                    elif msg[0] == "ready":
                        w.ready = True
                    else:
                        outcome = msg[1]
                        w.index = None
                        w.tasks_done += 1
                        replace = bool(max_tasks_per_worker and w.tasks_done >= max_tasks_per_worker)
                elif w.proc.sentinel in ready:
                    outcome, replace = _died(w, now), True
                elif w.index is not None and wall_limit is not None and now - w.started >= wall_limit:
                    outcome = TaskOutcome(w.index, TIMEOUT, None,
                                          f"wall-time limit of {wall_limit:g} s exceeded: process killed",
                                          "", now - w.started)
                    replace = True
                if replace:
                    (w.stop if outcome is not None and outcome.status == OK else w.kill)()
                    workers[i] = _Worker(ctx, fn) if (pending or outcome is None) else _Idle()
                if outcome is not None:
                    yield outcome
            workers = [w for w in workers if not isinstance(w, _Idle)]
            if pending and not workers:
                workers.append(_Worker(ctx, fn))
    finally:
        for w in workers:
            w.stop()


class _Idle:
    """Placeholder for a worker slot that needs no replacement (no tasks left)."""


def _died(w: _Worker, now: float) -> TaskOutcome | None:
    w.proc.join(1)
    code = w.proc.exitcode
    if w.index is None:
        if not w.ready:
            raise TbsimError(f"a batch worker process failed to start (exit code {code})")
        return None
    how = f"killed by signal {-code}" if code is not None and code < 0 else f"exit code {code}"
    return TaskOutcome(w.index, FAILED, None, f"the worker process died ({how})", "", now - w.started)


# -- isolation for dask and ray: one child process per task, killable -----------------------

def run_isolated(fn: Callable[[Any], Any], task: Any, index: int, wall_limit: float | None) -> TaskOutcome:
    """Run ``fn(task)`` in a fresh ``python -m tbsim.batch._child`` process; kill it at the limit.

    A plain subprocess (not multiprocessing) so that it works inside daemonic dask workers and
    ray workers alike. The child's stdout is redirected to stderr; the outcome comes back on
    the original stdout as a pickle.
    """
    payload = pickle.dumps((fn, task, index))
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join(p for p in sys.path if p)
    t0 = time.perf_counter()
    proc = subprocess.Popen([sys.executable, "-m", "tbsim.batch._child"], stdin=subprocess.PIPE,
                            stdout=subprocess.PIPE, env=env)
    try:
        out, _ = proc.communicate(payload, timeout=wall_limit)
    except subprocess.TimeoutExpired:
        proc.kill()
        proc.communicate()
        return TaskOutcome(index, TIMEOUT, None,
                           f"wall-time limit of {wall_limit:g} s exceeded: process killed",
                           "", time.perf_counter() - t0)
    try:
        return pickle.loads(out)
    except Exception:
        return TaskOutcome(index, FAILED, None,
                           f"the task's process died (exit code {proc.returncode})",
                           "", time.perf_counter() - t0)


def remote_call(fn: Callable[[Any], Any], task: Any, index: int, wall_limit: float | None) -> TaskOutcome:
    """What a dask or ray worker runs for one task."""
    if wall_limit is None:
        return call_guarded(fn, task, index)
    return run_isolated(fn, task, index, wall_limit)


# -- clusters -------------------------------------------------------------------------------

def check_reachable(address: str, what: str, seconds: float = 5.0) -> None:
    """Fail fast (TbsimError) when ``[scheme://]host:port`` does not accept a TCP connection:
    cluster clients otherwise retry for minutes before they give up."""
    import socket

    rest = address.split("://", 1)[-1].split("/", 1)[0]
    host, sep, port = rest.rpartition(":")
    if not sep or not port.isdigit():
        return  # e.g. ray's "auto": let the client find it
    host = host.strip("[]") or "127.0.0.1"
    try:
        socket.create_connection((host, int(port)), timeout=seconds).close()
    except OSError as exc:
        raise TbsimError(f"cannot reach the {what} at {address}: {exc}") from exc


# -- dask -----------------------------------------------------------------------------------

def _dask_outcomes(fn: Callable[[Any], Any], tasks: list[Any], jobs: int, address: str | None,
                   wall_limit: float | None) -> Iterator[TaskOutcome]:
    try:
        from dask.distributed import Client, LocalCluster, as_completed
    except ImportError as exc:
        raise TbsimError("backend dask needs dask.distributed: pip install 'dask[distributed]' "
                         f"(or the tbsim[dask] extra): {exc}") from exc
    cluster = None
    try:
        if address:
            check_reachable(address, "dask scheduler")
            client = Client(address, timeout=10)
        else:
            cluster = LocalCluster(n_workers=jobs, threads_per_worker=1, processes=True,
                                   dashboard_address=None)
            client = Client(cluster)
    except (OSError, TimeoutError) as exc:
        if cluster is not None:
            cluster.close()
        raise TbsimError(f"cannot reach the dask scheduler at {address or 'a local cluster'}: {exc}") from exc
    try:
        futures = {client.submit(remote_call, fn, t, i, wall_limit, pure=False): i
                   for i, t in enumerate(tasks)}
        for fut in as_completed(futures):
            try:
                yield fut.result()
            except Exception as exc:  # the worker itself was lost
                yield TaskOutcome(futures[fut], LOST, None, f"dask: {describe_exception(exc)}")
            fut.release()
    finally:
        client.close()
        if cluster is not None:
            cluster.close()


# -- ray ------------------------------------------------------------------------------------

def _ray_outcomes(fn: Callable[[Any], Any], tasks: list[Any], jobs: int, address: str | None,
                  wall_limit: float | None) -> Iterator[TaskOutcome]:
    try:
        import ray
    except ImportError as exc:
        raise TbsimError(f"backend ray needs ray: pip install ray (or the tbsim[ray] extra): {exc}") from exc
    started = False
    if not ray.is_initialized():
        try:
            if address:
                check_reachable(address, "ray cluster")
                ray.init(address=address, log_to_driver=False, logging_level=logging.WARNING)
            else:
                pythonpath = os.pathsep.join(p for p in sys.path if p)
                ray.init(num_cpus=jobs, include_dashboard=False, log_to_driver=False,
                         logging_level=logging.WARNING,
                         runtime_env={"env_vars": {"PYTHONPATH": pythonpath}})
        except (ConnectionError, RuntimeError, ValueError) as exc:
            raise TbsimError(f"cannot start or reach ray at {address or 'a local instance'}: {exc}") from exc
        started = True
    try:
        remote = ray.remote(num_cpus=1, max_retries=0)(remote_call)
        fn_ref = ray.put(fn)
        refs = {remote.remote(fn_ref, t, i, wall_limit): i for i, t in enumerate(tasks)}
        waiting = list(refs)
        while waiting:
            done, waiting = ray.wait(waiting, num_returns=1)
            for ref in done:
                try:
                    yield ray.get(ref)
                except Exception as exc:  # the worker itself was lost
                    yield TaskOutcome(refs[ref], LOST, None, f"ray: {describe_exception(exc)}")
    finally:
        if started:
            ray.shutdown()
