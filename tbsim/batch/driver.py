"""The resumable batch loop shared by ``tbsim batch`` and ``tbsim tournament``.

Given checked runs and a results file: skip the runs the file already has, play the rest in
parallel, append each row the moment its game ends, show progress, and at the end rewrite the
file in run order. Killing it at any point loses at most the games in flight.
"""

from __future__ import annotations

import argparse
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


# -- command-line pieces shared by batch and tournament ---------------------------------------

def add_batch_options(p: argparse.ArgumentParser) -> None:
    """Options both commands take (the scene file and the --set/--path/math options come from
    tbsim.commands._common.add_scene_options's vocabulary, re-declared here without --seed)."""
    p.add_argument("file", metavar="FILE.dsc", help="the description file")
    p.add_argument("--seeds", metavar="LIST",
                   help="seeds to play, e.g. 1-30 or 1,4,10-12 (default: the scene's own seed)")
    p.add_argument("--timeout", type=int, metavar="MS", help="override the scene's timeout (ms)")
    p.add_argument("--path", action="append", default=[], metavar="DIR",
                   help="directory whose modules may provide control systems (repeatable)")
    p.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                   help="an option every control system sees, after the scene's dictionary (repeatable)")
    mode = p.add_mutually_exclusive_group()
    mode.add_argument("--exact", dest="math", action="store_const", const="exact",
                      help="fdlibm math: bit-identical to Java TeamBots (the default)")
    mode.add_argument("--fast", dest="math", action="store_const", const="fast",
                      help="the platform's math library: faster, statistically equal games")
    p.add_argument("--strict", action="store_true", help="turn .dsc warnings into errors")
    p.add_argument("--jobs", "-j", type=int, metavar="N", help="parallel games (default: all cores)")
    p.add_argument("--backend", choices=("process", "dask", "ray"), default="process",
                   help="where games run: local processes (default), a dask or a ray cluster")
    p.add_argument("--address", metavar="ADDR",
                   help="dask scheduler (tcp://host:8786) or ray address (auto, ray://host:10001); "
                        "default: start a local cluster")
    p.add_argument("--wall-limit", type=float, metavar="S",
                   help="kill a game that runs longer than S seconds of wall time (recorded as timeout)")
    p.add_argument("--out", "-o", required=True, metavar="RESULTS.csv",
                   help="results file, one row per game; rerunning the command resumes it")
    p.add_argument("--retry-failed", action="store_true",
                   help="when resuming, play again the games recorded as failed or timed out")
    p.add_argument("--no-progress", dest="progress", action="store_const", const=False, default=None,
                   help="no progress bar (it is shown only on a terminal anyway)")


def check_batch_args(args: argparse.Namespace) -> None:
    if args.jobs is not None and args.jobs < 1:
        raise TbsimError(f"--jobs {args.jobs}: must be at least 1")
    if args.wall_limit is not None and not args.wall_limit > 0:
        raise TbsimError(f"--wall-limit {args.wall_limit:g}: must be positive")
    if args.timeout is not None and args.timeout <= 0:
        raise TbsimError(f"--timeout {args.timeout}: must be positive for a batch (games must end)")
    if args.address and args.backend == "process":
        raise TbsimError("--address needs --backend dask or --backend ray")


def seeds_of(args: argparse.Namespace) -> list[int | None]:
    from tbsim.batch.specs import parse_seeds

    if args.seeds is None:
        return [None]
    return list(parse_seeds(args.seeds))


def play_from_args(
    args: argparse.Namespace, pairs: Sequence[tuple[str | None, str | None]]
) -> tuple[list[PreparedRun], list[GameResult]]:
    """What `tbsim batch` and `tbsim tournament` share: every seed × (west, east) pairing of the
    command's scene, run (or resumed) into ``args.out``; failures are listed on stderr."""
    import sys

    from tbsim.batch.games import prepare
    from tbsim.batch.specs import RunSpec
    from tbsim.commands._common import load_scene, parse_sets

    check_batch_args(args)
    options = parse_sets(args.set)
    scene = load_scene(args)
    specs = [RunSpec(file=args.file, scene=scene, seed=seed, west=w, east=e, options=options,
                     math=args.math or "exact", timeout=args.timeout, paths=tuple(args.path))
             for seed in seeds_of(args) for w, e in pairs]
    runs = prepare(specs)
    results, resumed = run_batch(runs, args.out, jobs=args.jobs, backend=args.backend,
                                 address=args.address, wall_limit=args.wall_limit,
                                 retry_failed=args.retry_failed, progress=args.progress)
    if resumed:
        print(f"resumed {args.out}: {resumed} games were already there", file=sys.stderr)
    for r in results:
        if not r.ok:
            print(f"{r.west_team} v {r.east_team} seed {r.seed}: {r.status}: {r.error}",
                  file=sys.stderr)
    return runs, results
