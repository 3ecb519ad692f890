"""``tbsim experiment team``: does learning win games? The hybrid team with learned skills and
with scripted skills only, against every registered stock team, on both sides.

For each opponent, each variant (``hybrid_skills=learned`` / ``scripted``), each side and each of
``seeds`` kernel seeds, one game of ``game_time`` seconds of simulated time is played from
``descriptions/robocup.dsc`` (the hybrid team replaces one side, the stock team the other). The
same seeds are used for both variants, so the two are compared game for game (paired
differences). Writes ``DIR/games.csv`` (one row per game), ``DIR/league.csv`` (mean goal
difference and 95 % Student-t intervals per opponent and variant, per side and pooled, and the
paired learned − scripted difference) and ``DIR/REPORT.md``. Games already in ``games.csv``
(same configuration) are not played again, so an interrupted command can be started again.
"""

from __future__ import annotations

import csv
import json
import os
import time
from collections.abc import Callable, Sequence
from typing import Any

from tbsim.errors import TbsimError
from tbsim.experiments.stats import mean_ci

__all__ = ["VARIANTS", "SIDES", "run_team_league", "stock_team_names", "shipped_description",
           "league_rows"]

VARIANTS = ("learned", "scripted")
SIDES = ("west", "east")
GAME_FIELDS = ("opponent", "variant", "side", "seed", "hybrid_goals", "opponent_goals",
               "goal_difference", "status", "wall_s")


def stock_team_names() -> list[str]:
    """Every registered stock SoccerBots team (``STOCK_TEAMS``), in its registry order."""
    from tbsim.controllers.soccer.stock import STOCK_TEAMS

    return list(STOCK_TEAMS)


def shipped_description(name: str) -> str:
    """The path of a description shipped in ``tbsim.descriptions``."""
    import tbsim.descriptions

    path = os.path.join(os.path.dirname(tbsim.descriptions.__file__), name)
    if not os.path.exists(path):
        raise TbsimError(f"no shipped description {name}")
    return path


def _key(row: dict[str, Any]) -> tuple[str, str, str, str]:
    return (str(row["opponent"]), str(row["variant"]), str(row["side"]), str(row["seed"]))


def _read_games(path: str) -> dict[tuple[str, str, str, str], dict[str, Any]]:
    if not os.path.exists(path):
        return {}
    with open(path, newline="") as f:
        return {_key(r): r for r in csv.DictReader(f) if r.get("status") == "ok"}


def run_team_league(out: str, *, seeds: int = 10, seed: int = 1,
                    opponents: Sequence[str] | None = None, game_time: float = 120.0,
                    jobs: int | None = None, math: str = "exact",
                    options: Sequence[tuple[str, str]] = (),
                    progress: Callable[[str], None] | None = None,
                    command: str = "") -> dict[str, Any]:
    """Play the league (module docstring) into ``out``; returns the table's rows and counts."""
    from tbsim.batch import RunSpec

    if seeds < 1:
        raise TbsimError("--seeds must be at least 1")
    if game_time <= 0:
        raise TbsimError("--game-time must be positive")
    teams = list(opponents) if opponents else stock_team_names()
    known = set(stock_team_names())
    for t in teams:
        if t not in known:
            raise TbsimError(f"unknown stock team {t!r}; registered: {', '.join(sorted(known))}")
    os.makedirs(out, exist_ok=True)
    config = {"seeds": seeds, "seed": seed, "opponents": teams, "game_time_s": game_time,
              "math": math, "options": [list(o) for o in options], "file": "robocup.dsc"}
    cfg_path = os.path.join(out, "config.json")
    games_path = os.path.join(out, "games.csv")
    if os.path.exists(cfg_path):
        with open(cfg_path) as f:
            old = json.load(f)
        same = ("game_time_s", "math", "options", "file")
        if any(old.get(k) != config[k] for k in same):
            raise TbsimError(f"{out} holds a league of another configuration; use another --out")
    with open(cfg_path, "w") as f:
        json.dump(config, f, indent=1)
    done = _read_games(games_path)
    file = shipped_description("robocup.dsc")
    todo: list[tuple[dict[str, Any], Any]] = []
    for opp in teams:
        for variant in VARIANTS:
            for side in SIDES:
                for s in range(seed, seed + seeds):
                    ident = {"opponent": opp, "variant": variant, "side": side, "seed": s}
                    if _key(ident) in done:
                        continue
                    west, east = ("HybridTeam", opp) if side == "west" else (opp, "HybridTeam")
                    spec = RunSpec(file, seed=s, west=west, east=east, math=math,
                                   timeout=int(round(game_time * 1000)),
                                   options=(("hybrid_skills", variant), *options))
                    todo.append((ident, spec))
    t0 = time.time()
    new = 0
    fresh = not os.path.exists(games_path)
    log = open(games_path, "a", newline="")  # rows as games end, so a resume keeps them
    writer = csv.DictWriter(log, fieldnames=GAME_FIELDS, extrasaction="ignore")
    if fresh:
        writer.writeheader()
    try:
        _play(todo, jobs, done, writer, log, progress)
    finally:
        log.close()
    new = len(todo)
    rows = sorted(done.values(), key=lambda r: (str(r["opponent"]), str(r["variant"]),
                                                str(r["side"]), int(r["seed"])))
    with open(games_path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=GAME_FIELDS, extrasaction="ignore")
        w.writeheader()
        w.writerows(rows)
    rows = [r for r in rows if r["opponent"] in teams and seed <= int(r["seed"]) < seed + seeds]
    table = league_rows(rows, teams)
    _write_league(os.path.join(out, "league.csv"), table)
    _write_report(os.path.join(out, "REPORT.md"), table, config, command)
    return {"games": len(rows), "new_games": new, "elapsed_s": time.time() - t0, "table": table}


def _play(todo: list[tuple[dict[str, Any], Any]], jobs: int | None,
          done: dict[tuple[str, str, str, str], dict[str, Any]], writer: Any, log: Any,
          progress: Callable[[str], None] | None) -> None:
    from tbsim.batch import run_games

    new = 0
    for res in run_games([spec for _, spec in todo], jobs=jobs):
        ident = todo[res.index][0]
        row = dict(ident, status=res.status, wall_s=f"{res.wall_s:.2f}")
        if not res.ok:
            raise TbsimError(f"game {ident} {res.status}: {res.error}")
        ours, theirs = ((res.west_score, res.east_score) if ident["side"] == "west"
                        else (res.east_score, res.west_score))
        row.update(hybrid_goals=ours, opponent_goals=theirs,
                   goal_difference=int(ours or 0) - int(theirs or 0))
        done[_key(row)] = row
        writer.writerow(row)
        log.flush()
        new += 1
        if progress is not None:
            progress(f"{new}/{len(todo)} {ident['opponent']} {ident['variant']} {ident['side']} "
                     f"seed {ident['seed']}: {ours}-{theirs}")


def _ci(values: list[float]) -> dict[str, float]:
    m, _, lo, hi = mean_ci(values)
    return {"n": len(values), "mean": m, "lo": lo, "hi": hi}


def league_rows(rows: Sequence[dict[str, Any]], teams: Sequence[str]) -> list[dict[str, Any]]:
    """Per opponent: mean goal difference (and 95 % CI) of each variant, per side and pooled,
    and the paired learned − scripted difference over the same (side, seed) games."""
    gd: dict[tuple[str, str, str], dict[int, float]] = {}
    for r in rows:
        gd.setdefault((r["opponent"], r["variant"], r["side"]), {})[int(r["seed"])] = \
            float(r["goal_difference"])
    out = []
    for opp in teams:
        entry: dict[str, Any] = {"opponent": opp}
        for v in VARIANTS:
            pooled: list[float] = []
            for side in SIDES:
                vals = list(gd.get((opp, v, side), {}).values())
                entry[f"{v}_{side}"] = _ci(vals)
                pooled += vals
            entry[v] = _ci(pooled)
        diffs = []
        for side in SIDES:
            a = gd.get((opp, "learned", side), {})
            b = gd.get((opp, "scripted", side), {})
            diffs += [a[s] - b[s] for s in sorted(set(a) & set(b))]
        entry["paired_diff"] = _ci(diffs)
        out.append(entry)
    return out


def _fmt(c: dict[str, float]) -> str:
    if c["n"] == 0:
        return "—"
    if c["n"] < 2:
        return f"{c['mean']:+.2f}"
    return f"{c['mean']:+.2f} [{c['lo']:+.2f}, {c['hi']:+.2f}]"


def _write_league(path: str, table: list[dict[str, Any]]) -> None:
    cols = ["learned", "scripted", "paired_diff"] + [f"{v}_{s}" for v in VARIANTS for s in SIDES]
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["opponent"] + [f"{c}_{k}" for c in cols for k in ("n", "mean", "ci_lo", "ci_hi")])
        for e in table:
            w.writerow([e["opponent"]] + [f"{e[c][k]:.4f}" if k != "n" else e[c][k]
                                          for c in cols for k in ("n", "mean", "lo", "hi")])


def _verdict(c: dict[str, float]) -> str:
    if c["n"] < 2 or c["lo"] != c["lo"]:
        return "too few games"
    if c["lo"] > 0:
        return "learned skills help"
    if c["hi"] < 0:
        return "learned skills hurt"
    return "no clear difference"


def _write_report(path: str, table: list[dict[str, Any]], config: dict[str, Any],
                  command: str) -> None:
    lines = [
        "# Does learning win games? HybridTeam, learned vs scripted skills",
        "",
        f"Games of {config['game_time_s']:g} s simulated time from robocup.dsc, seeds "
        f"{config['seed']}..{config['seed'] + config['seeds'] - 1}, each on both sides "
        f"({config['math']} math). Goal difference is the hybrid team's goals minus the "
        "opponent's; brackets are 95 % Student-t intervals. The paired difference compares "
        "learned and scripted on the same (side, seed) games.",
        "",
    ]
    if command:
        lines += ["Command: `" + command + "`", ""]
    lines += ["| opponent | learned | scripted | learned − scripted (paired) | verdict |",
              "|---|---|---|---|---|"]
    for e in table:
        lines.append(f"| {e['opponent']} | {_fmt(e['learned'])} | {_fmt(e['scripted'])} | "
                     f"{_fmt(e['paired_diff'])} | {_verdict(e['paired_diff'])} |")
    verdicts: dict[str, list[str]] = {}
    for e in table:
        verdicts.setdefault(_verdict(e["paired_diff"]), []).append(e["opponent"])
    lines += ["", "Summary (paired learned − scripted, 95 % CI excluding 0):", ""]
    for v in ("learned skills help", "learned skills hurt", "no clear difference",
              "too few games"):
        if v in verdicts:
            lines.append(f"* {v}: {len(verdicts[v])} ({', '.join(verdicts[v])})")
    lines += ["", "By side (mean goal difference [95 % CI]):", "",
              "| opponent | learned, West | learned, East | scripted, West | scripted, East |",
              "|---|---|---|---|---|"]
    for e in table:
        lines.append(f"| {e['opponent']} | {_fmt(e['learned_west'])} | {_fmt(e['learned_east'])} "
                     f"| {_fmt(e['scripted_west'])} | {_fmt(e['scripted_east'])} |")
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")
