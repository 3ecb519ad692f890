"""Running many independent learning runs in parallel, through the batch executor.

This is the one place that talks to :mod:`tbsim.batch.executors`; ``tbsim learn`` and
``tbsim experiment`` both call :func:`run_specs`.
"""

from __future__ import annotations

import threading
from collections.abc import Sequence

from tbsim.experiments.progress import CsvRowCounter, ProgressBar, watch_rows
from tbsim.experiments.results import run_paths
from tbsim.experiments.runner import RunOutcome, LearningRunSpec, execute_run

__all__ = ["RunFailure", "run_specs"]


class RunFailure:
    """A run that raised: its spec and the error text."""

    def __init__(self, spec: LearningRunSpec, error: str, traceback: str) -> None:
        self.spec = spec
        self.error = error
        self.traceback = traceback


def run_specs(specs: Sequence[LearningRunSpec], *, jobs: int | None = None,
              progress: bool | None = None, backend: str = "process",
              address: str | None = None) -> tuple[list[RunOutcome], list[RunFailure]]:
    """Execute every run (in worker processes when there are several and ``jobs`` > 1, or on a
    dask or ray cluster: ``backend``, ``address``); returns the outcomes in spec order and the
    failures. ``progress``: None = on a terminal. Runs write their files themselves, so cluster
    workers need the output directory on a shared file system (docs/cluster.md)."""
    from tbsim.batch.executors import default_jobs, run_tasks

    specs = list(specs)
    if not specs:
        return [], []
    n_jobs = min(jobs or default_jobs(), len(specs))
    if backend == "process" and n_jobs == 1:
        backend = "inline"
    total = sum(s.episodes for s in specs)
    bar = ProgressBar(total, enabled=progress)
    files = [run_paths(s.out_dir, s.run)["csv"] for s in specs if s.out_dir]
    counter = CsvRowCounter(files)
    stop = threading.Event()
    watcher = watch_rows(bar, counter, stop)
    outcomes: dict[int, RunOutcome] = {}
    failures: list[RunFailure] = []
    try:
        for out in run_tasks(execute_run, specs, jobs=n_jobs, backend=backend,
                             address=address):
            if out.ok:
                outcomes[out.index] = out.result
            else:
                failures.append(RunFailure(specs[out.index], out.error, out.traceback))
    finally:
        stop.set()
        if watcher.is_alive():
            watcher.join()
        bar.close()
    return [outcomes[i] for i in sorted(outcomes)], failures
