"""``tbsim tournament FILE.dsc --teams A,B,C --seeds 1-10``: every ordered pairing, both sides.

Each team meets each other team once as West and once as East per seed, so no team profits from
a side (kick-off and field are not symmetric in SoccerBots). Self-play games (A against A) rank
nobody and are left out unless ``--self-play`` asks for them, e.g. to measure the side bias.
"""

from __future__ import annotations

import argparse
import csv
import io
import os
from pathlib import Path

from tbsim.commands._batch import add_batch_options, failure_status, play_from_args
from tbsim.errors import TbsimError


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "tournament", help="every team against every other, on both sides, over many seeds",
        description="Play every ordered pairing of the teams (each pair on both sides) for every "
                    "seed, print the standings (3 points a win, 1 a draw) and the head-to-head "
                    "table, write one CSV row per game (--out, resumable) and the standings CSV.")
    add_batch_options(p)
    p.add_argument("--teams", required=True, metavar="A,B,...|all",
                   help="comma-separated control systems, or 'all': every stock SoccerBots team")
    p.add_argument("--self-play", action="store_true", help="also play each team against itself")
    p.add_argument("--table", metavar="TABLE.csv",
                   help="standings CSV (default: the --out file's name with -table added)")
    p.set_defaults(func=run)


def stock_teams() -> list[str]:
    """The registered names of TeamBots' stock SoccerBots teams, in their registry order."""
    from tbsim.controllers.soccer.stock import STOCK_TEAMS

    return list(STOCK_TEAMS)


def parse_teams(text: str) -> list[str]:
    """``A,B,...`` as a list of names; ``all`` is every stock SoccerBots team."""
    if text.strip() == "all":
        return stock_teams()
    teams = [t.strip() for t in text.split(",")]
    if any(not t for t in teams):
        raise TbsimError(f"--teams {text!r}: empty team name")
    if len(set(teams)) != len(teams):
        raise TbsimError(f"--teams {text!r}: a team is named twice")
    if len(teams) < 2:
        raise TbsimError(f"--teams {text!r}: a tournament needs at least two teams")
    return teams


def pairings(teams: list[str], self_play: bool = False) -> list[tuple[str, str]]:
    """Every ordered (West, East) pair; with self_play also (A, A)."""
    return [(w, e) for w in teams for e in teams if w != e or self_play]


def default_table_path(out: str) -> str:
    p = Path(out)
    return str(p.with_name(f"{p.stem}-table{p.suffix or '.csv'}"))


def run(args: argparse.Namespace) -> int:
    from tbsim.batch.stats import pairing_matrix, standings

    teams = parse_teams(args.teams)
    _, results = play_from_args(args, pairings(teams, args.self_play))
    table = standings(results, teams)
    print(format_standings(table))
    print()
    print(format_matrix(pairing_matrix(results, teams), teams))
    table_path = args.table or default_table_path(args.out)
    write_table_csv(table, table_path)
    print(f"\ngames: {args.out}\nstandings: {table_path}")
    return failure_status(results)


TABLE_COLUMNS = ("rank", "team", "played", "wins", "draws", "losses", "goals_for",
                 "goals_against", "goal_difference", "points", "failed")


def format_standings(table: list) -> str:
    w = max(4, *(len(s.team) for s in table))
    head = f"{'#':>2}  {'team':<{w}}  {'P':>4} {'W':>4} {'D':>4} {'L':>4} {'GF':>5} {'GA':>5} {'GD':>5} {'Pts':>5}"
    lines = [head, "-" * len(head)]
    for i, s in enumerate(table, 1):
        fail = f"  ({s.failed} failed)" if s.failed else ""
        lines.append(f"{i:>2}  {s.team:<{w}}  {s.played:>4} {s.wins:>4} {s.draws:>4} {s.losses:>4} "
                     f"{s.goals_for:>5} {s.goals_against:>5} {s.goal_difference:>+5} {s.points:>5}{fail}")
    return "\n".join(lines)


def format_matrix(matrix: dict, teams: list[str]) -> str:
    """Rows: the West team; columns: the East team; cells: West's wins-draws-losses."""
    cells = {k: f"{v[1]}-{v[2]}-{v[3]}" for k, v in matrix.items()}
    corner = "West \\ East"
    w = max(len(corner), *(len(t) for t in teams))
    cw = max(7, *(len(t) for t in teams), *(len(c) for c in cells.values()))
    lines = [f"{corner:<{w}}  " + "  ".join(f"{t:>{cw}}" for t in teams)]
    for west in teams:
        row = [f"{cells.get((west, east), '.'):>{cw}}" for east in teams]
        lines.append(f"{west:<{w}}  " + "  ".join(row))
    lines.append("(cells: West's wins-draws-losses)")
    return "\n".join(lines)


def write_table_csv(table: list, path: str) -> None:
    buf = io.StringIO()
    out = csv.writer(buf, lineterminator="\n")
    out.writerow(TABLE_COLUMNS)
    for i, s in enumerate(table, 1):
        out.writerow([i, s.team, s.played, s.wins, s.draws, s.losses, s.goals_for, s.goals_against,
                      s.goal_difference, s.points, s.failed])
    tmp = path + ".tmp"
    try:
        with open(tmp, "w", encoding="utf-8", newline="") as f:
            f.write(buf.getvalue())
            f.flush()
            os.fsync(f.fileno())
        os.replace(tmp, path)
    except OSError as exc:
        raise TbsimError(f"--table {path}: cannot write: {exc.strerror}") from exc
