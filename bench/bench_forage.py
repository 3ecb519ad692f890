"""Benchmark the forage domain: steps per second of the stock Forage scenes and of a 100-robot scene.

    python bench/bench_forage.py [--steps N] [--quick]

Prints figures; asserts nothing. The stock scenes are read from ../shared/corpus when it is
there; the big scene is generated (100 MultiForageN150Sim robots running the stock ``forage``
team among 200 attractors, 12 squiggle balls, 60 obstacles, 8 walls and 4 bins, 50 m × 50 m).
"""

from __future__ import annotations

import argparse
import random
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
STOCK = ROOT.parent / "shared" / "corpus" / "teambots-2.0e" / "Domains"

N150 = "EDU.gatech.cc.is.abstractrobot.MultiForageN150Sim"


def big_scene_text(n_robots: int = 100, seed: int = 1) -> str:
    """A reproducible large forage world (the layout's own randomness is Python's, seeded)."""
    rnd = random.Random(seed)
    size = 25.0
    lines = [f"bounds -{size} {size} -{size} {size}\nseed 3\ntimestep 100\n"]
    for _ in range(n_robots):
        x, y = rnd.uniform(-20, 20), rnd.uniform(-20, 20)
        lines.append(f"robot {N150} forage {x:.3f} {y:.3f} {rnd.uniform(0, 6.28):.3f} x000000 xFF0000 2\n")
    for _ in range(60):
        x, y = rnd.uniform(-24, 24), rnd.uniform(-24, 24)
        lines.append(f"object EDU.gatech.cc.is.simulation.ObstacleSim {x:.3f} {y:.3f} 0 "
                     f"{rnd.uniform(0.1, 0.5):.2f} xC0C0C0 x000000 2\n")
    for x1, y1, x2, y2 in ((-24, -24, 24, -24), (24, -24, 24, 24), (24, 24, -24, 24),
                           (-24, 24, -24, -24), (-10, 5, 10, 5), (-10, -5, 10, -5),
                           (5, -15, 5, -8), (-5, 8, -5, 15)):
        lines.append(f"linearobject EDU.cmu.cs.coral.simulation.LinearObstacleSim {x1} {y1} {x2} {y2} "
                     "0.2 xC0C0C0 x000000 2\n")
    for x, y in ((-12, -12), (12, -12), (12, 12), (-12, 12)):
        lines.append(f"object EDU.gatech.cc.is.simulation.BinSim {x} {y} 0 0.5 x0000BB x000000 4\n")
    for _ in range(200):
        x, y = rnd.uniform(-23, 23), rnd.uniform(-23, 23)
        lines.append(f"object EDU.gatech.cc.is.simulation.AttractorSim {x:.3f} {y:.3f} 0 0.0762 "
                     "x0000FF x000000 0\n")
    for _ in range(12):
        x, y = rnd.uniform(-5, 5), rnd.uniform(-5, 5)
        lines.append(f"object EDU.gatech.cc.is.simulation.SquiggleBallSim {x:.3f} {y:.3f} 0 0.0762 "
                     "xFFA000 x000000 0\n")
    return "".join(lines)


def steps_per_second(scene, math: str, steps: int) -> tuple[float, dict]:
    from tbsim.kernel import Kernel

    k = Kernel(scene, math=math, timeout=10**9)
    k.start_trial()
    k.run_trial(max_steps=2)  # warm the caches
    t0 = time.perf_counter()
    k.run_trial(max_steps=steps)
    dt = time.perf_counter() - t0
    report = k.end_trial().report.get("forage", {})
    return steps / dt, report


def main() -> None:
    from tbsim import dsc

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--steps", type=int, default=600, help="steps per stock measurement")
    ap.add_argument("--big-steps", type=int, default=100, help="steps of the 100-robot scene")
    ap.add_argument("--quick", action="store_true", help="fewer steps")
    args = ap.parse_args()
    if args.quick:
        args.steps, args.big_steps = 100, 20
    scenes = []
    for name in ("Forage/forage.dsc", "ForageAAAI97/forage.dsc", "Walls/walls.dsc"):
        path = STOCK / name
        if path.is_file():
            scenes.append((name, dsc.load(str(path)), args.steps))
        else:
            print(f"{name}: not found under {STOCK} (skipped)")
    scenes.append(("generated 100-robot forage", dsc.parse_text(big_scene_text(), "big/forage.dsc"),
                   args.big_steps))
    for name, scene, steps in scenes:
        robots = sum(1 for e in scene.entities if e.kind == "robot")
        for math in ("exact", "fast"):
            sps, report = steps_per_second(scene, math, steps)
            picked = sum(report.get("picked_up", {}).values())
            print(f"{name:28s} {len(scene.entities):4d} objects {robots:3d} robots  {math:5s}: "
                  f"{sps:8.1f} steps/s  ({steps} steps, {picked} pick-ups)")


if __name__ == "__main__":
    main()
