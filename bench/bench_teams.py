"""Benchmark full stock games: whole-process wall time and the scores for seeds 1-10.

    python bench/bench_teams.py [--repeat N] [--seeds 1-10] [--math exact|fast|both]

Goal (issue 4): no slower than the Java original on the developer machine, about 1.0 s for
BasicTeam vs BasicTeam and 1.3 s for AIKHomoG vs SchemaDemo (whole process, 12,001 steps).
"""

from __future__ import annotations

import argparse
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
STOCK = ROOT / "descriptions" / "robocup.dsc"

PAIRINGS = (("BasicTeam", "BasicTeam"), ("AIKHomoG", "SchemaDemo"))


def scene_for(west: str, east: str, tmp: Path) -> Path:
    text = STOCK.read_text(encoding="latin-1")
    text = text.replace("AIKHomoG", "\x00W").replace("SchemaDemo", "\x00E")
    text = text.replace("\x00W", west).replace("\x00E", east)
    path = tmp / f"{west}-{east}.dsc"
    path.write_text(text, encoding="latin-1")
    return path


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--seeds", default="1-10")
    ap.add_argument("--math", default="both", choices=("exact", "fast", "both"))
    args = ap.parse_args()
    lo, _, hi = args.seeds.partition("-")
    seeds = range(int(lo), int(hi or lo) + 1)
    maths = ("exact", "fast") if args.math == "both" else (args.math,)
    with tempfile.TemporaryDirectory() as d:
        tmp = Path(d)
        print("== whole-process wall time, `tbsim run --quiet`, 12,001 steps ==")
        for west, east in PAIRINGS:
            path = scene_for(west, east, tmp)
            for math in maths:
                ts = []
                for _ in range(args.repeat):
                    t0 = time.perf_counter()
                    subprocess.run([sys.executable, "-m", "tbsim", "run", str(path), "--quiet", f"--{math}"],
                                   check=True, cwd=ROOT)
                    ts.append(time.perf_counter() - t0)
                print(f"  {west} vs {east} ({math}): min {min(ts):.2f} s, median {statistics.median(ts):.2f} s")
        from tbsim import dsc
        from tbsim.kernel import Kernel

        print(f"== scores, seeds {seeds.start}-{seeds.stop - 1} ==")
        for west, east in PAIRINGS:
            scene = dsc.load(str(scene_for(west, east, tmp)))
            for math in maths:
                scores = []
                for seed in seeds:
                    r = Kernel(scene, math=math, seed=seed).run().trials[0].report
                    scores.append(f"{seed}:{r['west']}-{r['east']}")
                print(f"  {west} vs {east} ({math}): {'  '.join(scores)}")


if __name__ == "__main__":
    main()
