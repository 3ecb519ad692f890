"""Benchmark the kernel: the idle 12,001-step stock game, per-step cost split, and scaling in robots.

    python bench/bench_kernel.py [--quick] [--cpu]

Run it with ``TBSIM_PURE_PYTHON=1`` for the pure-Python build's figures.

Prints figures; asserts nothing. Figures to compare with: the Java original runs the idle stock game
in about 0.6 s of whole-process wall time on the developer machine (issue 3).
"""

from __future__ import annotations

import argparse
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

STOCK = ROOT / "descriptions" / "robocup.dsc"

def scene_text(n_robots: int, west: str, east: str, timeout: int = 600000) -> str:
    from tbsim.testing import soccer_scene_text

    return soccer_scene_text(west, east, per_side=n_robots // 2, timeout=timeout)


def whole_process(path: str, repeat: int, extra: list[str]) -> list[float]:
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        subprocess.run([sys.executable, "-m", "tbsim", "run", path, "--quiet", *extra], check=True, cwd=ROOT)
        times.append(time.perf_counter() - t0)
    return times


#: the clock of the in-process split; ``--cpu`` makes it this process's CPU time (a loaded machine)
CLOCK = time.perf_counter


def split_cost(path: str, math: str, steps: int) -> tuple[float, float, int]:
    """Seconds per step in the control phase and in the physics phase (in-process)."""
    from tbsim import dsc
    from tbsim.kernel import Kernel

    k = Kernel(dsc.load(path), math=math)
    world = k.start_trial()
    ctrls = world.controllers
    movers = world.movers
    clock = CLOCK
    tc = tp = 0.0
    t = 0
    for _ in range(steps):
        world.sim_time = t
        a = clock()
        for c in ctrls:
            c.step()
        b = clock()
        for o in movers:
            o.step(50, world)
        tp += clock() - b
        tc += b - a
        t += 50
    return tc / steps, tp / steps, len(world.robots)


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--quick", action="store_true", help="fewer repeats and steps")
    ap.add_argument("--cpu", action="store_true", help="time the per-step split in CPU seconds")
    args = ap.parse_args()
    if args.cpu:
        global CLOCK
        CLOCK = time.process_time
    repeat = 2 if args.quick else 5
    with tempfile.TemporaryDirectory() as tmp:
        idle = os.path.join(tmp, "idle.dsc")
        Path(idle).write_text(scene_text(10, "ControlSystemSS", "ControlSystemSS"))
        print("== idle stock game, 12,001 steps, whole `tbsim run --quiet` process ==")
        for math in ("exact", "fast"):
            ts = whole_process(idle, repeat, [f"--{math}"])
            print(f"  {math:5}: min {min(ts):.3f} s, median {statistics.median(ts):.3f} s over {repeat} runs")
        t0 = time.perf_counter()
        subprocess.run([sys.executable, "-c", "import tbsim.cli, tbsim.dsc, tbsim.kernel, tbsim.plugins; "
                        "tbsim.plugins.build_registry()"], check=True, cwd=ROOT)
        print(f"  start-up alone (imports + registry): {time.perf_counter() - t0:.3f} s")
        steps = 2000 if args.quick else 12001
        print(f"== cost per step, split (in-process, {steps} steps) ==")
        for team in ("ControlSystemSS", "GoToBall", "BasicTeam"):
            for n in (10, 40, 160):
                if n == 160 and team == "BasicTeam" and args.quick:
                    continue
                path = os.path.join(tmp, f"{team}-{n}.dsc")
                Path(path).write_text(scene_text(n, team, team))
                for math in ("exact", "fast"):
                    s = steps if n == 10 else max(200, steps // (n // 10) ** 2 * 4)
                    tc, tp, nr = split_cost(path, math, s)
                    print(f"  {team:15} {nr:4} robots {math:5}: control {tc * 1e6:8.1f} us/step, "
                          f"physics {tp * 1e6:8.1f} us/step, total {(tc + tp) * 1e6:8.1f} us/step "
                          f"({(tc + tp) * 1e6 / nr:6.2f} us per robot-step)")


if __name__ == "__main__":
    main()
