"""The resumable batch loop shared by ``tbsim batch`` and ``tbsim tournament`` (their options are in
:mod:`tbsim.commands._batch`).

Given checked runs and a results file: skip the runs the file already has, play the rest in
parallel, append each row the moment its game ends, show progress, and at the end rewrite the
file in run order. Killing it at any point loses at most the games in flight.
"""

from __future__ import annotations

from collections.abc import Sequence

from tbsim.batch.executors import LOST
from tbsim.batch.games import PreparedRun, run_prepared
from tbsim.batch.progress import Progress
from tbsim.batch.results_csv import ResultsFile
from tbsim.batch.specs import GameResult, run_key
from tbsim.errors import TbsimError


class BatchIncomplete(TbsimError):
    """Games the cluster lost were not recorded: the same command retries them (exit status 1)."""

    exit_status = 1

    def __init__(self, lost: list[GameResult], out: str) -> None:
        first = lost[0].error
        super().__init__(f"{len(lost)} games were lost by the cluster and not recorded in {out} "
                         f"(run the same command again to retry them); the first: {first}")
        self.lost = lost


def key_of(run: PreparedRun) -> tuple[str, ...]:
    s = run.spec
    return run_key(s.label, run.seed, run.west_team, run.east_team, s.options_text(), s.math, run.timeout)


def run_batch(
    runs: Sequence[PreparedRun],
    out: str,
    *,
    jobs: int | None = None,
    backend: str = "process",
    address: str | None = None,
    wall_limit: float | None = None,
    retry_failed: bool = False,
    progress: bool | None = None,
    what: str = "games",
) -> tuple[list[GameResult], int]:
    """Play what ``out`` lacks; return (every run's result in run order, games resumed from out)."""
    results = ResultsFile(out).open()
    try:
        keys = [key_of(r) for r in runs]
        if retry_failed:
            results.drop([k for k in keys if k in results.finished and not results.finished[k].ok])
        todo, seen = [], set(results.finished)
        for i, (run, k) in enumerate(zip(runs, keys)):
            if k not in seen:
                seen.add(k)
                todo.append((i, run))
        lost: list[GameResult] = []
        distinct = len(set(keys))
        resumed = distinct - len(todo)
        bar = Progress(distinct, resumed, enabled=progress, what=what)
        bar.show()
        try:
            if todo:
                for result in run_prepared(todo, jobs=jobs, backend=backend, address=address,
                                           wall_limit=wall_limit):
                    if result.status == LOST:
                        lost.append(result)
                    else:
                        results.append(result)
                    bar.advance(failed=not result.ok)
        finally:
            bar.close()
        results.rewrite_in_order(keys)
        if lost:
            raise BatchIncomplete(lost, out)
        return [results.finished[k] for k in keys], resumed
    finally:
        results.close()
