"""``tbsim batch FILE.dsc --seeds 1-30 --out results.csv``: many headless games, in parallel, resumable."""

from __future__ import annotations

import argparse
import sys

from tbsim.batch.driver import add_batch_options, check_batch_args, run_batch, seeds_of


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "batch", help="play many headless games in parallel (resumable CSV of results)",
        description="Play a scene for many seeds in parallel processes (or on a dask/ray cluster), "
                    "one CSV row per game, then print the mean score per side with a 95%% "
                    "confidence interval and the wins/draws/losses. Run the same command again "
                    "to resume a killed batch.")
    add_batch_options(p)
    p.add_argument("--west", metavar="TEAM", help="control system for every West robot (x < 0)")
    p.add_argument("--east", metavar="TEAM", help="control system for every East robot (x >= 0)")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from tbsim.batch.games import prepare
    from tbsim.batch.specs import RunSpec
    from tbsim.batch.stats import format_summary, summarise
    from tbsim.commands._common import load_scene, parse_sets

    check_batch_args(args)
    options = parse_sets(args.set)
    scene = load_scene(args)
    specs = [RunSpec(file=args.file, scene=scene, seed=seed, west=args.west, east=args.east,
                     options=options, math=args.math or "exact", timeout=args.timeout,
                     paths=tuple(args.path))
             for seed in seeds_of(args)]
    runs = prepare(specs)
    results, resumed = run_batch(runs, args.out, jobs=args.jobs, backend=args.backend,
                                 address=args.address, wall_limit=args.wall_limit,
                                 retry_failed=args.retry_failed, progress=args.progress)
    if resumed:
        print(f"resumed {args.out}: {resumed} games were already there", file=sys.stderr)
    for r in results:
        if not r.ok:
            print(f"seed {r.seed}: {r.status}: {r.error}", file=sys.stderr)
    print(format_summary(summarise(results), runs[0].west_team, runs[0].east_team))
    print(f"results: {args.out}")
    return 0
