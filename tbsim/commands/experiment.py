"""``tbsim experiment SUITE``: ``paper`` reproduces Leng & Lim (2011) — Table 1, Figs 6, 7, 9, 11 —
as CSV files, PNG plots (with matplotlib) and ``REPORT.md``; ``team`` plays the hybrid team with
learned and with scripted skills against every stock team (league table, ``REPORT.md``);
``cooperative`` trains the hybrid team's shared role policy online over full games (learning
curve)."""

from __future__ import annotations

import argparse
import os
import sys

from tbsim.commands._batch import add_backend, check_backend_args
from tbsim.errors import TbsimError
from tbsim.commands._common import (
    add_jobs,
    add_math,
    add_out,
    add_quiet,
    add_seed,
    add_set,
    check_jobs,
    math_of,
    parse_sets,
)


#: the paper profiles' sizes for --help (a literal, so that the CLI starts without importing the
#: experiments; tests/paper checks it against tbsim.experiments.paper.PROFILES)
PROFILE_HELP = {
    "quick": "250 episodes, 2 runs per Table 1 cell, 5 per curve, sensitivity study "
             "2 runs x 250 episodes; about 2-3 min",
    "full": "2000 episodes, 30 runs per Table 1 cell and curve, sensitivity study "
            "4 runs x 1000 episodes; at most about 40 min (3.4 M episodes)",
    "smoke": "12 episodes, 2 runs; seconds (for tests)",
}


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "experiment", help="reproduce the experiments of Leng & Lim (2011) (tables, plots, report)",
        description="paper: run the learning experiments of Leng & Lim (2011) and write Table 1, "
                    "Figs 6, 7, 9 and 11, the same figures for Peng's Q(lambda) and true online "
                    "Sarsa(lambda), and a sensitivity study over the choices the paper leaves "
                    "open, as CSV and PNG files and REPORT.md (timings apart, in TIMING.md); "
                    "progress lines with an ETA go to stderr. team: the hybrid "
                    "team (learned vs scripted skills) against every stock team, both sides, "
                    "league table and REPORT.md. cooperative: the hybrid team learns its role "
                    "policy online over full games (learning curve). Complete runs found in DIR "
                    "are reused, so an interrupted command can be started again.")
    p.add_argument("suite", choices=("paper", "team", "cooperative"), help="the experiment suite")
    p.add_argument("--profile", choices=tuple(PROFILE_HELP), default="quick",
                   help="paper: how much to run (times on a 2-core machine with --jobs 2): "
                        + "; ".join(f"{n}: {about}" for n, about in PROFILE_HELP.items()))
    add_out(p, "DIR", "output directory")
    add_jobs(p, "parallel worker processes (default: all cores)")
    add_backend(p, "paper: the learning runs")
    p.add_argument("--only", metavar="NAMES",
                   help="paper: comma-separated experiments, e.g. table1,fig9, or a prefix "
                        "ending in * such as sens_* (default: all)")
    add_seed(p, "seed of run 0 (run r uses seed+r)", default=1)
    p.add_argument("--seeds", type=int, default=10,
                   help="team: games per opponent, variant and side (default 10)")
    p.add_argument("--game-time", type=float, default=120.0, metavar="S",
                   help="team, cooperative: simulated seconds per game (default 120)")
    p.add_argument("--opponents", metavar="TEAMS",
                   help="team, cooperative: comma-separated stock teams (team: default every "
                        "registered one; cooperative: default GoToBall,BasicTeam)")
    p.add_argument("--games", type=int, default=40,
                   help="cooperative: games to train for (default 40)")
    p.add_argument("--eval-every", type=int, default=0, metavar="N",
                   help="cooperative: also play a greedy evaluation game after every N games")
    add_set(p, "team, cooperative: an option for the hybrid team; paper: a reading of an open "
               "choice (alpha_mode=total|per_weight, shooting_alpha_mode=..., "
               "geometry=near|random|away|far|fast, goalie=tracking|patrol) or a scenario "
               "option as interception.KEY=V / shooting.KEY=V (repeatable)")
    add_quiet(p)
    add_math(p)
    p.set_defaults(func=experiment)


def _command(args: argparse.Namespace) -> str:
    return "tbsim experiment " + " ".join(sys.argv[2:]) if len(sys.argv) > 2 else \
        f"tbsim experiment {args.suite} --out {args.out}"


def experiment(args: argparse.Namespace) -> int:
    check_jobs(args)
    check_backend_args(args)
    if args.backend != "process" and args.suite != "paper":
        raise TbsimError(f"--backend {args.backend}: only the paper suite runs on a cluster")
    if args.suite == "team":
        return _team(args)
    if args.suite == "cooperative":
        return _cooperative(args)
    from tbsim.experiments.suite import run_paper

    only = [s.strip() for s in args.only.split(",") if s.strip()] if args.only else None
    command = "tbsim experiment " + " ".join(sys.argv[2:]) if len(sys.argv) > 2 else \
        f"tbsim experiment paper --profile {args.profile} --out {args.out}"
    res = run_paper(args.out, profile_name=args.profile, jobs=args.jobs, only=only,
                    seed=args.seed, math=math_of(args), progress=not args.quiet,
                    command=command, sets=parse_sets(args.set),
                    backend=args.backend, address=args.address)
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


def _teams(text: str | None) -> list[str] | None:
    return [t.strip() for t in text.split(",") if t.strip()] if text else None


def _team(args: argparse.Namespace) -> int:
    from tbsim.experiments.team import run_team_league

    progress = None if args.quiet else (lambda line: print(line, file=sys.stderr, flush=True))
    res = run_team_league(args.out, seeds=args.seeds, seed=args.seed,
                          opponents=_teams(args.opponents), game_time=args.game_time,
                          jobs=args.jobs, math=math_of(args),
                          options=tuple(parse_sets(args.set).items()), progress=progress,
                          command=_command(args))
    if not args.quiet:
        print(f"{res['games']} games ({res['new_games']} new) in {res['elapsed_s'] / 60:.1f} min")
        print(f"report: {os.path.join(args.out, 'REPORT.md')}")
    return 0


def _cooperative(args: argparse.Namespace) -> int:
    from tbsim.experiments.cooperative import run_cooperative

    progress = None if args.quiet else (lambda line: print(line, file=sys.stderr, flush=True))
    res = run_cooperative(args.out, games=args.games, seed=args.seed,
                          opponents=_teams(args.opponents), game_time=args.game_time,
                          eval_every=args.eval_every, math=math_of(args),
                          options=tuple(parse_sets(args.set).items()), progress=progress,
                          command=_command(args))
    if not args.quiet:
        print(f"{res['games']} games ({res['new_games']} new) in {res['elapsed_s'] / 60:.1f} min")
        print(f"report: {os.path.join(args.out, 'REPORT.md')}")
    return 0
