"""Benchmark the Cye domains: the cost of a step, per robot, in exact and fast math.

    python bench/bench_cye.py [--steps N] [--quick]

Prints figures (CPU time, so other work on a shared machine does not inflate them); asserts
nothing. Scenes: TeamBots' own Cye/cye.dsc (one ControlCye) and CyeSoccer/CyeSoccer.dsc (one
GoToBall and a ball), and tbsim's test scenes with six ControlCyes against obstacles and three
GoToBalls with two balls (tests/cye/data). "robot" is the Cye's own physics step (polygon
collisions, pushes); "control" its control system; "step" the whole world step.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
DATA = ROOT / "tests" / "cye" / "data"
SCENES = ("Cye/cye.dsc", "cye_collisions.dsc", "CyeSoccer/CyeSoccer.dsc", "cyesoccer_crowd.dsc")


def measure(path: Path, math: str, steps: int) -> dict[str, float]:
    """CPU µs per world step, per robot physics step and per control step."""
    from tbsim import dsc
    from tbsim.cye.robot import SimpleCyeSim
    from tbsim.kernel import Kernel

    k = Kernel(dsc.load(str(path)), math=math, timeout=10**9)
    world = k.start_trial()
    k.run_trial(max_steps=2)  # warm the caches
    spent = {"robot": 0.0, "control": 0.0}
    clock = time.process_time

    def timed(obj, method: str, key: str) -> None:  # type: ignore[no-untyped-def]
        inner = getattr(obj, method)

        def wrapper(*args):  # type: ignore[no-untyped-def]
            t0 = clock()
            try:
                return inner(*args)
            finally:
                spent[key] += clock() - t0

        setattr(obj, method, wrapper)

    robots = [o for o in world.objects if isinstance(o, SimpleCyeSim)]
    t0 = clock()
    k.run_trial(max_steps=steps)
    total = clock() - t0
    for r in robots:
        timed(r, "step", "robot")
    for c in world.controllers:
        timed(c, "step", "control")
    k.run_trial(max_steps=steps)
    n = steps * len(robots)
    return {"robots": len(robots), "step": 1e6 * total / steps,
            "robot": 1e6 * spent["robot"] / n, "control": 1e6 * spent["control"] / n}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--steps", type=int, default=2000, help="steps per measurement")
    ap.add_argument("--quick", action="store_true", help="200 steps")
    args = ap.parse_args()
    steps = 200 if args.quick else args.steps
    print(f"{'scene':28} {'math':5} {'robots':>6} {'µs/step':>9} {'µs/robot-step':>14} "
          f"{'µs/control-step':>16}")
    for name in SCENES:
        for math in ("exact", "fast"):
            m = measure(DATA / name, math, steps)
            print(f"{name:28} {math:5} {m['robots']:6d} {m['step']:9.1f} {m['robot']:14.1f} "
                  f"{m['control']:16.1f}")


if __name__ == "__main__":
    main()
