"""Java-vs-tbsim table for the scenes whose randomness is TeamBots' unseeded ``Math.random()``.

    python3 bench/bench_randomness.py [--seeds 1-20] [--horizons 60000,300000] [--soccer [--soccer-seeds 1-30]]
    python3 bench/bench_randomness.py --soccer-only [--soccer-seeds 1-30]

Plays the stock Forage and ForageAAAI97 files (tests/teams/data/{Forage,ForageAAAI97}/forage.dsc)
for 300 s with tbsim seeds 1-20 and compares them with the committed Java runs
(tests/teams/data/java_forage_runs.json, 25 per file) at each horizon: first pick-up time,
pick-ups, runs with a pick-up within 2 s, deliveries per class. Prints the means, the test
(Mann-Whitney U, or Fisher's exact test for the 2 s proportion) and its two-sided p-value;
``*`` marks p < 0.01, the level tests/teams/test_teams3_randomness.py asserts.

``--soccer`` adds the three SoccerBots teams that call ``Math.random()`` (DaveHeteroG,
DoogHeteroG, DoogHomoG): for each against SchemaDemo and BasicTeam, whole exact-mode games with
tbsim seeds 1-30 against the 30 unseeded Java games of tests/teams/data/java_games_teams3.json,
mean goals per side and Mann-Whitney U (the test suite does the same on the first 120 s, seeds
1-10). This takes about 2-3 CPU seconds per game. ``--soccer-only`` prints just that table.
"""

from __future__ import annotations

import argparse
import json
import re
import sys
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO))

from tbsim import dsc  # noqa: E402
from tbsim.forage.events import compare, summarise  # noqa: E402
from tbsim.kernel import Kernel  # noqa: E402
from tbsim.rank_tests import mann_whitney  # noqa: E402

DATA = REPO / "tests" / "teams" / "data"
DOMAINS = ("Forage", "ForageAAAI97")


def tbsim_events(domain: str, seed: int, timeout_ms: int) -> list[dict]:
    """The pick-up and put-down events of one exact-mode tbsim run of the stock file."""
    scene = dsc.load(str(DATA / domain / "forage.dsc"))
    result = Kernel(scene, seed=seed, timeout=timeout_ms, math="exact").run()
    return result.trials[0].report["forage"]["events"]


def soccer_scene(west: str, east: str):  # type: ignore[no-untyped-def]
    """robocup.dsc with ``west`` on the AIKHomoG lines and ``east`` on the SchemaDemo lines."""
    path = REPO / "descriptions" / "robocup.dsc"
    text = path.read_text(encoding="latin-1")
    text = re.sub(r"(SocSmallSim\s+)(AIKHomoG|SchemaDemo)\b",
                  lambda m: m.group(1) + (west if m.group(2) == "AIKHomoG" else east), text)
    return dsc.parse_text(text, str(path))


def soccer_table(seeds: list[int]) -> None:
    """Goals per side of whole games, Java's unseeded runs against tbsim's seeds."""
    java = json.loads((DATA / "java_games_teams3.json").read_text())["unseeded"]
    pairings = sorted({(g["west"], g["east"]) for g in java})
    print(f"\nSoccerBots, whole games: Java 30 unseeded runs per pairing, tbsim seeds {seeds[0]}-{seeds[-1]}")
    print(f"  {'pairing':<28} {'side':<5} {'Java':>6} {'tbsim':>6}  {'p (Mann-Whitney U)':>18}")
    for west, east in pairings:
        jscores = [g["score"] for g in java if (g["west"], g["east"]) == (west, east)]
        start = time.perf_counter()
        ours = []
        for s in seeds:
            kernel = Kernel(soccer_scene(west, east), seed=s, math="exact")
            kernel.run()
            report = kernel.world.ball.report()
            ours.append((report["west"], report["east"]))
        wall = time.perf_counter() - start
        for side, label in ((0, "West"), (1, "East")):
            a = [j[side] for j in jscores]
            b = [o[side] for o in ours]
            p = mann_whitney(a, b).p
            flag = " *" if p < 0.01 else ""
            print(f"  {west + ' v ' + east:<28} {label:<5} {sum(a) / len(a):>6.2f} {sum(b) / len(b):>6.2f}  "
                  f"{p:>18.4f}{flag}")
        print(f"  ({len(seeds)} tbsim games in {wall:.0f} s)")


def seed_range(text: str) -> list[int]:
    lo, _, hi = text.partition("-")
    return list(range(int(lo), int(hi or lo) + 1))


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--seeds", default="1-20", help="tbsim seeds, e.g. 1-20")
    ap.add_argument("--horizons", default="60000,300000", help="comma-separated horizons (ms)")
    ap.add_argument("--soccer", action="store_true", help="also compare the three Math.random() soccer teams")
    ap.add_argument("--soccer-seeds", default="1-30", help="tbsim seeds for --soccer")
    ap.add_argument("--soccer-only", action="store_true", help="only the soccer table (no forage runs)")
    args = ap.parse_args()
    if args.soccer_only:
        soccer_table(seed_range(args.soccer_seeds))
        return 0
    seeds = seed_range(args.seeds)
    horizons = [int(h) for h in args.horizons.split(",")]
    java = json.loads((DATA / "java_forage_runs.json").read_text())
    for domain in DOMAINS:
        start = time.perf_counter()
        runs = [tbsim_events(domain, s, max(horizons)) for s in seeds]
        wall = time.perf_counter() - start
        jruns = [r["events"] for r in java["runs"][domain]]
        print(f"\n{domain}/forage.dsc: Java {len(jruns)} runs, tbsim seeds {args.seeds} ({wall:.1f} s)")
        print(f"  {'horizon':>8} {'quantity':<26} {'Java':>9} {'tbsim':>9}  {'test':<15} {'p':>8}")
        for h in horizons:
            rows = compare([summarise(e, h) for e in jruns], [summarise(e, h) for e in runs])
            for c in rows:
                flag = " *" if c.result.p < 0.01 else ""
                print(f"  {h // 1000:>6} s {c.name:<26} {c.mean_a:>9.2f} {c.mean_b:>9.2f}  "
                      f"{c.test:<15} {c.result.p:>8.4f}{flag}")
    if args.soccer:
        soccer_table(seed_range(args.soccer_seeds))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
