"""Benchmark the Book, Roads and Walls stock scenes: µs per robot-step, in exact and fast math.

    python bench/bench_roads_book.py [--steps N]

A robot-step is one robot's control step plus its physics step (the scene's wall time per step,
static objects included, divided by the number of robots). The scenes are the stock files kept
as test data (tests/*/data/<Domain>/). Prints figures; asserts nothing.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

SCENES = (
    "tests/book/data/Book/exercise2.1.dsc",
    "tests/book/data/Book/exercise2.3.dsc",
    "tests/book/data/Book/exercise2.4.dsc",
    "tests/walls/data/Walls/walls.dsc",
    "tests/roads/data/Roads/roads.dsc",
    "tests/roads/data/Roads/kuwait.dsc",
)


def us_per_robot_step(path: Path, math: str, steps: int) -> tuple[float, int]:
    from tbsim import dsc
    from tbsim.kernel import Kernel

    k = Kernel(dsc.load(str(path)), math=math, timeout=0)
    k.start_trial()
    k.run_trial(max_steps=2)  # warm the caches
    t0 = time.perf_counter()
    k.run_trial(max_steps=steps)
    dt = time.perf_counter() - t0
    robots = len(k.world.robots)
    return dt / steps / robots * 1e6, robots


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--steps", type=int, default=2000, help="steps per measurement")
    args = ap.parse_args()
    print(f"{'scene':<22} {'robots':>6} {'exact µs/robot-step':>20} {'fast µs/robot-step':>19}")
    for rel in SCENES:
        path = ROOT / rel
        exact, n = us_per_robot_step(path, "exact", args.steps)
        fast, _ = us_per_robot_step(path, "fast", args.steps)
        print(f"{path.name:<22} {n:>6} {exact:>20.1f} {fast:>19.1f}")


if __name__ == "__main__":
    main()
