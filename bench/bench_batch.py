"""Benchmark: 30 full BasicTeam-vs-BasicTeam games with ``tbsim batch`` against one ``tbsim run``
process per game, one after another.

    python3 bench/bench_batch.py [--games 30] [--jobs 2] [--sequential 6 | --sequential all] [--fast]

The batch is ``tbsim batch descriptions/robocup.dsc --seeds 1-N --west BasicTeam --east BasicTeam
--jobs J``. ``tbsim run`` has no --west/--east, so the sequential runs use a copy of robocup.dsc
whose robot lines name BasicTeam (the same scene otherwise: same games, checked score by score).
By default the sequential figure is extrapolated from the first 6 seeds (say ``--sequential all``
to time all of them). Prints wall times, games per minute, CPU seconds per game (which other
work on a shared machine does not inflate) and the load average before and after.
"""

from __future__ import annotations

import argparse
import csv
import json
import os
import re
import subprocess
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
SCENE = REPO / "descriptions" / "robocup.dsc"


def basic_vs_basic_copy(directory: str) -> str:
    text = SCENE.read_text(encoding="latin-1")
    text = re.sub(r"(SocSmallSim\s+)(AIKHomoG|SchemaDemo)\b", r"\1BasicTeam", text)
    path = os.path.join(directory, "basic_vs_basic.dsc")
    Path(path).write_text(text, encoding="latin-1")
    return path


def child_cpu() -> float:
    """CPU seconds used by finished child processes (and their waited-for descendants)."""
    t = os.times()
    return t.children_user + t.children_system


def load() -> str:
    try:
        return " ".join(f"{x:.2f}" for x in os.getloadavg())
    except OSError:
        return "?"


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--games", type=int, default=30)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--sequential", default="6", help="how many seeds to time one by one, or 'all'")
    ap.add_argument("--fast", action="store_true", help="fast math instead of exact")
    args = ap.parse_args()
    math = ["--fast"] if args.fast else ["--exact"]
    n_seq = args.games if args.sequential == "all" else min(int(args.sequential), args.games)
    env = dict(os.environ, PYTHONPATH=str(REPO) + os.pathsep + os.environ.get("PYTHONPATH", ""))
    tbsim = [sys.executable, "-m", "tbsim"]
    print(f"cpus usable: {len(os.sched_getaffinity(0))}, load average before: {load()}")

    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "results.csv")
        cmd = [*tbsim, "batch", str(SCENE), "--seeds", f"1-{args.games}", "--west", "BasicTeam",
               "--east", "BasicTeam", "--jobs", str(args.jobs), "--out", out, *math]
        t0, c0 = time.perf_counter(), child_cpu()
        subprocess.run(cmd, check=True, cwd=REPO, env=env, stdout=subprocess.DEVNULL)
        batch_s, batch_cpu = time.perf_counter() - t0, child_cpu() - c0
        with open(out, newline="") as f:
            rows = {int(r["seed"]): r for r in csv.DictReader(f)}
        game_s = [float(r["wall_s"]) for r in rows.values()]
        assert all(r["status"] == "ok" for r in rows.values()), "a game failed"
        print(f"tbsim batch, {args.games} games, --jobs {args.jobs}: {batch_s:.1f} s wall, "
              f"{args.games / batch_s * 60:.1f} games/min "
              f"(a game: {sum(game_s) / len(game_s):.2f} s mean wall inside the worker; "
              f"CPU {batch_cpu:.1f} s in all, {batch_cpu / args.games:.2f} s per game)")

        dsc = basic_vs_basic_copy(tmp)
        seq = []
        c0 = child_cpu()
        for seed in range(1, n_seq + 1):
            t0 = time.perf_counter()
            p = subprocess.run([*tbsim, "run", dsc, "--seed", str(seed), "--json", *math], check=True,
                               cwd=REPO, env=env, capture_output=True, text=True)
            seq.append(time.perf_counter() - t0)
            trial = json.loads(p.stdout)["trials"][0]
            row = rows[seed]
            same = (str(trial["west"]), str(trial["east"])) == (row["west_score"], row["east_score"])
            assert same, f"seed {seed}: tbsim run gave {trial['west']}:{trial['east']}, batch {row}"
        seq_cpu = (child_cpu() - c0) / n_seq
        per_game = sum(seq) / len(seq)
        total = per_game * args.games
        how = "measured" if n_seq == args.games else f"extrapolated from {n_seq} runs"
        print(f"tbsim run one process at a time: {per_game:.2f} s per game; {args.games} games "
              f"{total:.1f} s ({how}), {60 / per_game:.1f} games/min; CPU {seq_cpu:.2f} s per game; "
              "same scores as the batch")
        print(f"speed-up of the batch: {total / batch_s:.2f}x")
    print(f"load average after: {load()}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
