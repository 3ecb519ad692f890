"""``tbsim experiment cooperative``: the hybrid team learns its role policy online over matches.

Game g (0-based) is played against ``opponents[g % k]``, on the West side for the first k games,
the East side for the next k, and so on, with kernel seed ``seed + g`` and
``hybrid_role_policy=sarsa``: it starts from the learner game g − 1 saved
(``hybrid_role_load``) and saves its own (``hybrid_role_save``, ``DIR/learners/gNNNN.npz``). So the
learning curve is a deterministic function of the seed and the command, and a stopped command
resumes from the last finished game. Each training game is paired with a *baseline* game — the
same opponent, side and seed with the fixed rules (``hybrid_defenders`` default) — so the curve
can be read against what the untrained team does in the same games. With ``eval_every`` N, a
greedy game (``hybrid_role_learning=false``, no exploration, no update) follows every N-th
training game on the next seed.

Writes ``DIR/curve.csv`` (one row per game) and ``DIR/REPORT.md``.
"""

from __future__ import annotations

import csv
import json
import os
import time
from collections.abc import Callable, Sequence
from typing import Any

from tbsim.errors import TbsimError
from tbsim.experiments.stats import mean_ci, moving_average
from tbsim.experiments.team import shipped_description, stock_team_names

__all__ = ["run_cooperative", "DEFAULT_OPPONENTS"]

DEFAULT_OPPONENTS = ("GoToBall", "BasicTeam")
FIELDS = ("game", "kind", "opponent", "side", "seed", "hybrid_goals", "opponent_goals",
          "goal_difference", "baseline_goal_difference", "decisions")


def _learner(out: str, g: int) -> str:
    return os.path.join(out, "learners", f"g{g:04d}.npz")


def _play(file: str, seed: int, side: str, opp: str, timeout: int, math: str,
          options: dict[str, str]) -> tuple[int, int]:
    """One game in this process (each game has its own kernel and run context; games depend on
    the last one's learner file, so they are played in order); (hybrid goals, opponent goals)."""
    from tbsim.batch import RunSpec
    from tbsim.batch.games import play

    west, east = ("HybridTeam", opp) if side == "west" else (opp, "HybridTeam")
    spec = RunSpec(file, seed=seed, west=west, east=east, math=math, timeout=timeout,
                   options=tuple(options.items()))
    res = play(spec)
    ws, es = int(res["west"] or 0), int(res["east"] or 0)
    return (ws, es) if side == "west" else (es, ws)


def run_cooperative(out: str, *, games: int = 40, seed: int = 1,
                    opponents: Sequence[str] | None = None, game_time: float = 120.0,
                    eval_every: int = 0, math: str = "exact",
                    options: Sequence[tuple[str, str]] = (),
                    progress: Callable[[str], None] | None = None,
                    command: str = "") -> dict[str, Any]:
    """Train for ``games`` games into ``out`` (module docstring); resumes what ``out`` holds."""
    teams = list(opponents) if opponents else list(DEFAULT_OPPONENTS)
    known = set(stock_team_names())
    for t in teams:
        if t not in known:
            raise TbsimError(f"unknown stock team {t!r}; registered: {', '.join(sorted(known))}")
    if games < 1:
        raise TbsimError("--games must be at least 1")
    os.makedirs(os.path.join(out, "learners"), exist_ok=True)
    config = {"seed": seed, "opponents": teams, "game_time_s": game_time, "math": math,
              "eval_every": eval_every, "options": [list(o) for o in options]}
    cfg_path = os.path.join(out, "config.json")
    if os.path.exists(cfg_path):
        with open(cfg_path) as f:
            if json.load(f) != config:
                raise TbsimError(f"{out} holds a run of another configuration; use another --out")
    with open(cfg_path, "w") as f:
        json.dump(config, f, indent=1)
    curve_path = os.path.join(out, "curve.csv")
    rows: list[dict[str, Any]] = []
    if os.path.exists(curve_path):
        with open(curve_path, newline="") as f:
            rows = list(csv.DictReader(f))
    done = sum(1 for r in rows if r["kind"] == "train")
    # a training game whose learner file is missing did not finish: drop it and what follows
    while done and not os.path.exists(_learner(out, done - 1)):
        done -= 1
    rows = [r for r in rows if int(r["game"]) < done]
    file = shipped_description("robocup.dsc")
    timeout = int(round(game_time * 1000))
    extra = dict(options)
    t0 = time.time()
    with open(curve_path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=FIELDS)
        w.writeheader()
        w.writerows(rows)
        for g in range(done, games):
            opp = teams[g % len(teams)]
            side = "west" if (g // len(teams)) % 2 == 0 else "east"
            s = seed + g
            train = {**extra, "hybrid_role_policy": "sarsa", "hybrid_role_save": _learner(out, g)}
            if g > 0:
                train["hybrid_role_load"] = _learner(out, g - 1)
            ours, theirs = _play(file, s, side, opp, timeout, math, train)
            b_ours, b_theirs = _play(file, s, side, opp, timeout, math, extra)
            row = {"game": g, "kind": "train", "opponent": opp, "side": side, "seed": s,
                   "hybrid_goals": ours, "opponent_goals": theirs, "goal_difference": ours - theirs,
                   "baseline_goal_difference": b_ours - b_theirs,
                   "decisions": _decisions(_learner(out, g))}
            rows.append(row)
            w.writerow(row)
            if eval_every and (g + 1) % eval_every == 0:
                ev = {**extra, "hybrid_role_policy": "sarsa", "hybrid_role_learning": "false",
                      "hybrid_role_load": _learner(out, g)}
                e_ours, e_theirs = _play(file, s + 100000, side, opp, timeout, math, ev)
                b2 = _play(file, s + 100000, side, opp, timeout, math, extra)
                row = {"game": g, "kind": "eval", "opponent": opp, "side": side,
                       "seed": s + 100000, "hybrid_goals": e_ours, "opponent_goals": e_theirs,
                       "goal_difference": e_ours - e_theirs,
                       "baseline_goal_difference": b2[0] - b2[1], "decisions": ""}
                rows.append(row)
                w.writerow(row)
            f.flush()
            if progress is not None:
                progress(f"game {g + 1}/{games} vs {opp} ({side}): {ours}-{theirs} "
                         f"(rules {b_ours}-{b_theirs})")
    _report(os.path.join(out, "REPORT.md"), rows, config, command)
    return {"games": games, "new_games": games - done, "elapsed_s": time.time() - t0,
            "rows": rows}


def _decisions(path: str) -> int:
    """Decision steps the learner has taken so far (from its saved statistics)."""
    from tbsim.learning.persistence import read_agent_metadata

    return int(read_agent_metadata(path)["stats"]["steps"])


def _ci_text(x: list[float]) -> str:
    m, _, lo, hi = mean_ci(x)
    return f"{m:+.2f} [{lo:+.2f}, {hi:+.2f}] (n = {len(x)})" if len(x) > 1 else f"{m:+.2f}"


def _report(path: str, rows: list[dict[str, Any]], config: dict[str, Any], command: str) -> None:
    train = [r for r in rows if r["kind"] == "train"]
    gd = [float(r["goal_difference"]) for r in train]
    base = [float(r["baseline_goal_difference"]) for r in train]
    adv = [a - b for a, b in zip(gd, base)]
    ma = moving_average(adv, 10)
    half = len(adv) // 2
    lines = ["# Cooperative learning: the hybrid team's shared Sarsa(λ) role policy", "",
             f"{len(train)} training games of {config['game_time_s']:g} s against "
             f"{', '.join(config['opponents'])} (alternating, sides alternating), seeds from "
             f"{config['seed']}. *Advantage* = goal difference of the learning team minus that "
             "of the fixed rules (2 defenders) in the same game (opponent, side, seed).", ""]
    if command:
        lines += ["Command: `" + command + "`", ""]
    if train:
        lines += [f"* goal difference, learning team: {_ci_text(gd)}",
                  f"* goal difference, fixed rules: {_ci_text(base)}",
                  f"* advantage, all games: {_ci_text(adv)}"]
        if half >= 2:
            lines += [f"* advantage, first {half} games: {_ci_text(adv[:half])}",
                      f"* advantage, last {len(adv) - half} games: {_ci_text(adv[half:])}"]
    evals = [r for r in rows if r["kind"] == "eval"]
    if evals:
        ev = [float(r["goal_difference"]) - float(r["baseline_goal_difference"]) for r in evals]
        lines.append(f"* advantage of the greedy policy in evaluation games: {_ci_text(ev)}")
    lines += ["", "| game | opponent | side | GD learning | GD rules | advantage, mean of last 10 |",
              "|---|---|---|---|---|---|"]
    for r, m in zip(train, ma):
        lines.append(f"| {int(r['game']) + 1} | {r['opponent']} | {r['side']} | "
                     f"{int(r['goal_difference']):+d} | {int(r['baseline_goal_difference']):+d} | "
                     f"{m:+.2f} |")
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")
