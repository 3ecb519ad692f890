"""``tbsim experiment paper``: reproduce Leng & Lim (2011) — Table 1, Figs 6, 7, 9, 11 — as CSV
files, PNG plots (with matplotlib) and ``REPORT.md``."""

from __future__ import annotations

import argparse
import os
import sys

from tbsim.commands._common import add_jobs, add_math, add_out, add_quiet, add_seed, check_jobs, math_of


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "experiment", help="reproduce the experiments of Leng & Lim (2011) (tables, plots, report)",
        description="Run the learning experiments of Leng & Lim (2011) and write Table 1, Figs 6, "
                    "7, 9 and 11 as CSV and PNG files and REPORT.md. Complete runs found in DIR are "
                    "reused, so an interrupted command can be started again.")
    p.add_argument("suite", choices=("paper",), help="the experiment suite")
    p.add_argument("--profile", choices=("quick", "full"), default="quick",
                   help="quick: a few minutes on 2 cores; full: 30 runs x 2000 episodes (hours)")
    add_out(p, "DIR", "output directory")
    add_jobs(p, "parallel worker processes (default: all cores)")
    p.add_argument("--only", metavar="NAMES",
                   help="comma-separated experiments, e.g. table1,fig9 (default: all)")
    add_seed(p, "seed of run 0 (run r uses seed+r)", default=1)
    add_quiet(p)
    add_math(p)
    p.set_defaults(func=experiment)


def experiment(args: argparse.Namespace) -> int:
    from tbsim.experiments.suite import run_paper

    check_jobs(args)
    only = [s.strip() for s in args.only.split(",") if s.strip()] if args.only else None
    command = "tbsim experiment " + " ".join(sys.argv[2:]) if len(sys.argv) > 2 else \
        f"tbsim experiment paper --profile {args.profile} --out {args.out}"
    res = run_paper(args.out, profile_name=args.profile, jobs=args.jobs, only=only,
                    seed=args.seed, math=math_of(args),
                    progress=False if args.quiet else None, command=command)
    if not args.quiet:
        verdicts: dict[str, int] = {}
        for c in res["claims"]:
            verdicts[c.verdict] = verdicts.get(c.verdict, 0) + 1
        print(f"{res['runs']} runs ({res['new_episodes']} new episodes, {res['steps']} steps) in "
              f"{res['elapsed_s'] / 60:.1f} min")
        print("claims: " + ", ".join(f"{k} {v}" for k, v in sorted(verdicts.items())))
        if not res["plots"]:
            print("note: matplotlib is not installed, so no PNG plots were drawn (CSV files only); "
                  "pip install 'tbsim[plot]' to get them", file=sys.stderr)
        print(f"report: {os.path.join(args.out, 'REPORT.md')}")
    return 0
