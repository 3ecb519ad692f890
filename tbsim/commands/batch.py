"""``tbsim batch FILE.dsc --seeds 1-30 --out results.csv``: many headless games, in parallel, resumable."""

from __future__ import annotations

import argparse

from tbsim.commands._batch import add_batch_options, failure_status, play_from_args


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
    from tbsim.batch.stats import format_summary, summarise

    runs, results = play_from_args(args, [(args.west, args.east)])
    print(format_summary(summarise(results), runs[0].west_team, runs[0].east_team))
    print(f"results: {args.out}")
    return failure_status(results)
