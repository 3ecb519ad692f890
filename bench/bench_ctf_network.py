"""Benchmark: per-robot-step cost of the capture-the-flag and Network robots.

    python3 bench/bench_ctf_network.py [--ctf-steps 6500] [--net-steps 101] [--repeat 3] [--fast]

Runs TeamBots' ``Domains/CTF/basic.dsc`` (6 CaptureSim robots with the stock Clay teams, 32
objects; the first 6500 steps hold every capture of the game) and ``Domains/Network/demo.dsc``
(3 NetNodeSim nodes passing one message), in process, and prints the best wall time over the
repeats and the cost per robot-step (control system + physics of the whole world, divided by
robots × steps) in µs, plus the process CPU time, which other work on a shared machine does not
inflate. Exact (fdlibm) math unless --fast.
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

from tbsim import dsc
from tbsim.kernel import Kernel

REPO = Path(__file__).resolve().parents[1]
CTF = REPO / "tests" / "ctf" / "data" / "basic.dsc"
NETWORK = REPO / "tests" / "network" / "data" / "demo.dsc"


def measure(path: Path, steps: int, repeat: int, math: str) -> tuple[int, float, float]:
    scene = dsc.load(str(path))
    best_wall = best_cpu = float("inf")
    robots = 0
    for _ in range(repeat):
        kernel = Kernel(scene, math=math, timeout=10**9)
        kernel.start_trial()
        robots = len(kernel.world.robots)
        w0, c0 = time.perf_counter(), time.process_time()
        kernel.run_trial(max_steps=steps)
        best_wall = min(best_wall, time.perf_counter() - w0)
        best_cpu = min(best_cpu, time.process_time() - c0)
    return robots, best_wall, best_cpu


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--ctf-steps", type=int, default=6500)
    ap.add_argument("--net-steps", type=int, default=101)
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--fast", action="store_true", help="platform math instead of fdlibm")
    args = ap.parse_args()
    math = "fast" if args.fast else "exact"
    for name, path, steps in (("CTF basic.dsc", CTF, args.ctf_steps),
                              ("Network demo.dsc", NETWORK, args.net_steps)):
        robots, wall, cpu = measure(path, steps, args.repeat, math)
        per = 1e6 * cpu / (robots * steps)
        print(f"{name}: {robots} robots x {steps} steps ({math}): best wall {wall:.3f} s, "
              f"cpu {cpu:.3f} s, {per:.1f} us per robot-step (cpu), "
              f"{1e6 * wall / (robots * steps):.1f} us (wall)")


if __name__ == "__main__":
    main()
