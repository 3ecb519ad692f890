"""The command-line side shared by ``tbsim batch`` and ``tbsim tournament``: their options, their
checks, and the call into :func:`tbsim.batch.driver.run_batch`."""

from __future__ import annotations

import argparse
import re
import sys
from collections.abc import Sequence

from tbsim.batch.driver import run_batch
from tbsim.batch.games import PreparedRun, prepare
from tbsim.batch.specs import GameResult, RunSpec, parse_seeds
from tbsim.commands._common import (
    add_file,
    add_jobs,
    add_math,
    add_out,
    add_path,
    add_set,
    add_strict,
    add_timeout,
    check_jobs,
    load_scene,
    math_of,
    parse_sets,
)
from tbsim.errors import TbsimError


def add_backend(p: argparse.ArgumentParser, what: str = "games") -> None:
    """--backend and --address: where the work runs (local processes, or a dask or ray cluster)."""
    p.add_argument("--backend", choices=("process", "dask", "ray"), default="process",
                   help=f"where {what} run: local processes (default), a dask or a ray cluster")
    p.add_argument("--address", metavar="ADDR",
                   help="dask scheduler (tcp://host:8786) or ray address (auto, ray://host:10001); "
                        "default: start a local cluster")


def check_backend_args(args: argparse.Namespace) -> None:
    if args.address and args.backend == "process":
        raise TbsimError("--address needs --backend dask or --backend ray")


def add_batch_options(p: argparse.ArgumentParser) -> None:
    """Options both commands take: the scene's (without --seed: --seeds) and the batch's."""
    add_file(p)
    p.add_argument("--seeds", metavar="LIST",
                   help="seeds to play, e.g. 1-30 or 1,4,10-12 (default: the scene's own seed)")
    add_timeout(p)
    add_path(p)
    add_set(p)
    add_math(p)
    add_strict(p)
    add_jobs(p)
    add_backend(p, "games")
    p.add_argument("--wall-limit", type=float, metavar="S",
                   help="kill a game that runs longer than S seconds of wall time (recorded as timeout)")
    add_out(p, "RESULTS.csv", "results file, one row per game; rerunning the command resumes it")
    p.add_argument("--retry-failed", action="store_true",
                   help="when resuming, play again the games recorded as failed or timed out")
    p.add_argument("--record-dir", metavar="DIR",
                   help="write an HTML replay of each game played into DIR "
                        "(WEST-v-EAST-seedN.html; games resumed from --out are not replayed)")
    p.add_argument("--record-seeds", metavar="LIST",
                   help="with --record-dir: replay only the games of these seeds, e.g. 3,7 (default: all)")
    p.add_argument("--no-progress", dest="progress", action="store_const", const=False, default=None,
                   help="no progress bar (it is shown only on a terminal anyway)")


def check_batch_args(args: argparse.Namespace) -> None:
    check_jobs(args)
    if args.wall_limit is not None and not args.wall_limit > 0:
        raise TbsimError(f"--wall-limit {args.wall_limit:g}: must be positive")
    if args.timeout is not None and args.timeout <= 0:
        raise TbsimError(f"--timeout {args.timeout}: must be positive for a batch (games must end)")
    if args.record_seeds is not None and args.record_dir is None:
        raise TbsimError("--record-seeds needs --record-dir")
    check_backend_args(args)


def seeds_of(args: argparse.Namespace) -> list[int | None]:
    if args.seeds is None:
        return [None]
    return list(parse_seeds(args.seeds))


def _with_replays(runs: list[PreparedRun], folder: str, seeds: str | None) -> list[PreparedRun]:
    """Runs whose games write an HTML replay into ``folder`` (those of ``seeds`` only, if given)."""
    import dataclasses
    import os

    chosen = None if seeds is None else set(parse_seeds(seeds))
    try:
        os.makedirs(folder, exist_ok=True)
    except OSError as exc:
        raise TbsimError(f"--record-dir {folder}: {exc.strerror}") from None
    out = []
    for run in runs:
        if chosen is None or run.seed in chosen:
            name = re.sub(r"[^A-Za-z0-9._+-]", "_", f"{run.west_team}-v-{run.east_team}-seed{run.seed}") + ".html"
            spec = dataclasses.replace(run.spec, record=os.path.join(folder, name))
            run = dataclasses.replace(run, spec=spec)
        out.append(run)
    return out


def play_from_args(
    args: argparse.Namespace, pairs: Sequence[tuple[str | None, str | None]]
) -> tuple[list[PreparedRun], list[GameResult]]:
    """What `tbsim batch` and `tbsim tournament` share: every seed × (west, east) pairing of the
    command's scene, run (or resumed) into ``args.out``; failures are listed on stderr."""
    check_batch_args(args)
    options = parse_sets(args.set)
    scene = load_scene(args)
    specs = [RunSpec(file=args.file, scene=scene, seed=seed, west=w, east=e, options=options,
                     math=math_of(args), timeout=args.timeout, paths=tuple(args.path))
             for seed in seeds_of(args) for w, e in pairs]
    runs = prepare(specs, warn=lambda w: print(w.format(), file=sys.stderr))
    if args.record_dir is not None:
        runs = _with_replays(runs, args.record_dir, args.record_seeds)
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


def failure_status(results: Sequence[GameResult]) -> int:
    """Exit status of a batch: 1 (with a count on stderr) if any game failed or timed out."""
    failed = sum(1 for r in results if not r.ok)
    if not failed:
        return 0
    print(f"error: {failed} of {len(results)} games failed or went past the wall limit"
          " (listed above; the CSV has a row for each)", file=sys.stderr)
    return 1
