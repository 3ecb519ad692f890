"""Per-call cost of tbsim's fdlibm port against the C library (:mod:`math`).

Run from the checkout: ``python3 bench/bench_jmath.py [--n N] [--repeat R]``. Argument ranges are
the simulator's typical ones (spec §0.5): atan2 of y, x in [-3, 3]; sin/cos of angles in [0, 2π]
and [-π, π]; acos in [-1, 1]; log of nextGaussian's s in (0, 1). Prints nanoseconds per call,
best of R runs, with the cost of the bare loop (about 10 ns) subtracted.
"""

from __future__ import annotations

import argparse
import math
import random
import sys
import time
from pathlib import Path
from typing import Callable

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from tbsim.jmath import fdlibm  # noqa: E402
from tbsim.jrandom import JavaRandom  # noqa: E402


def _loop1(f: Callable[[float], float], xs: list[float]) -> float:
    t = time.perf_counter()
    for a in xs:
        f(a)
    return time.perf_counter() - t


def _loop2(f: Callable[[float, float], float], ys: list[float], xs: list[float]) -> float:
    t = time.perf_counter()
    for a, b in zip(ys, xs):
        f(a, b)
    return time.perf_counter() - t


def _empty1(xs: list[float]) -> float:
    t = time.perf_counter()
    for _a in xs:
        pass
    return time.perf_counter() - t


def _empty2(ys: list[float], xs: list[float]) -> float:
    t = time.perf_counter()
    for _a, _b in zip(ys, xs):
        pass
    return time.perf_counter() - t


def _best(run: Callable[[], float], repeat: int) -> float:
    return min(run() for _ in range(repeat))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--n", type=int, default=200_000, help="calls per timing run")
    parser.add_argument("--repeat", type=int, default=5, help="runs; the best is reported")
    args = parser.parse_args()
    n, repeat = args.n, args.repeat
    rng = random.Random(1)
    two_pi = 2.0 * math.pi
    ranges1 = {
        "sin [0,2pi]": (fdlibm.sin, math.sin, [rng.uniform(0.0, two_pi) for _ in range(n)]),
        "sin [-pi,pi]": (fdlibm.sin, math.sin, [rng.uniform(-math.pi, math.pi) for _ in range(n)]),
        "cos [0,2pi]": (fdlibm.cos, math.cos, [rng.uniform(0.0, two_pi) for _ in range(n)]),
        "cos [-pi,pi]": (fdlibm.cos, math.cos, [rng.uniform(-math.pi, math.pi) for _ in range(n)]),
        "acos [-1,1]": (fdlibm.acos, math.acos, [rng.uniform(-1.0, 1.0) for _ in range(n)]),
        "log (0,1)": (fdlibm.log, math.log, [rng.uniform(1e-9, 1.0) for _ in range(n)]),
    }
    ys = [rng.uniform(-3.0, 3.0) for _ in range(n)]
    xs = [rng.uniform(-3.0, 3.0) for _ in range(n)]

    base1 = _best(lambda: _empty1(xs), repeat)
    base2 = _best(lambda: _empty2(ys, xs), repeat)
    print(f"Python {sys.version.split()[0]}; {n} calls per run, best of {repeat}; ns per call, "
          f"bare loop subtracted ({base1 / n * 1e9:.0f} / {base2 / n * 1e9:.0f} ns)")
    print(f"{'function':16s} {'fdlibm':>8s} {'math':>8s} {'ratio':>6s}")

    def report(name: str, mine: float, ref: float, base: float) -> None:
        a = (mine - base) / n * 1e9
        b = (ref - base) / n * 1e9
        print(f"{name:16s} {a:8.0f} {b:8.0f} {a / b:6.1f}")

    report("atan2 [-3,3]^2",
           _best(lambda: _loop2(fdlibm.atan2, ys, xs), repeat),
           _best(lambda: _loop2(math.atan2, ys, xs), repeat), base2)
    for name, (mine, ref, data) in ranges1.items():
        report(name, _best(lambda: _loop1(mine, data), repeat),
               _best(lambda: _loop1(ref, data), repeat), base1)

    rnd = JavaRandom(8)
    t = _best(lambda: _loop0(rnd.next_double, n), repeat)
    print(f"{'next_double':16s} {(t - base1) / n * 1e9:8.0f} {'':>8s}   (JavaRandom)")
    rnd = JavaRandom(8)
    t = _best(lambda: _loop0(rnd.next_gaussian, n), repeat)
    print(f"{'next_gaussian':16s} {(t - base1) / n * 1e9:8.0f} {'':>8s}   (JavaRandom)")


def _loop0(f: Callable[[], float], n: int) -> float:
    r = range(n)
    t = time.perf_counter()
    for _ in r:
        f()
    return time.perf_counter() - t


if __name__ == "__main__":
    main()
