"""Per-call cost of tbsim's fdlibm port against the C library (:mod:`math`), and of JavaRandom.

Run from the checkout: ``python3 bench/bench_jmath.py [--n N] [--repeat R]``. Argument ranges are
the simulator's typical ones (spec §0.5): atan2 of y, x in [-3, 3]; sin/cos of angles in [0, 2π]
and [-π, π]; tan in [0, π] (segment objects take tan(atan(m) + π/2)) and [-π, π]; atan in [-3, 3];
acos in [-1, 1]; log of nextGaussian's s in (0, 1). Prints nanoseconds per call, loop
included (the cost of calling a trivial Python function is printed for scale); every case is timed
once per round for R rounds and its best round counts (robust against other processes).
"""

from __future__ import annotations

import argparse
import math
import random
import sys
import time
from functools import partial
from pathlib import Path
from typing import Callable

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from tbsim.jmath import fdlibm  # noqa: E402
from tbsim.jrandom import JavaRandom  # noqa: E402


def _time_unary(f: Callable[[float], float], xs: list[float]) -> float:
    t = time.perf_counter()
    for a in xs:
        f(a)
    return time.perf_counter() - t


def _time_binary(f: Callable[[float, float], float], ys: list[float], xs: list[float]) -> float:
    t = time.perf_counter()
    for a, b in zip(ys, xs):
        f(a, b)
    return time.perf_counter() - t


def _time_nullary(f: Callable[[], object], n: int) -> float:
    r = range(n)
    t = time.perf_counter()
    for _ in r:
        f()
    return time.perf_counter() - t


def _identity(a: float, b: float = 0.0) -> float:
    return a


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--n", type=int, default=100_000, help="calls per timing")
    parser.add_argument("--repeat", type=int, default=15, help="rounds; the best counts")
    args = parser.parse_args()
    n = args.n
    rng = random.Random(1)
    two_pi = 2.0 * math.pi
    data = {
        "[0,2pi]": [rng.uniform(0.0, two_pi) for _ in range(n)],
        "[-pi,pi]": [rng.uniform(-math.pi, math.pi) for _ in range(n)],
        "[0,pi]": [rng.uniform(0.0, math.pi) for _ in range(n)],
        "[-1,1]": [rng.uniform(-1.0, 1.0) for _ in range(n)],
        "(0,1)": [rng.uniform(1e-9, 1.0) for _ in range(n)],
    }
    ys = [rng.uniform(-3.0, 3.0) for _ in range(n)]
    xs = [rng.uniform(-3.0, 3.0) for _ in range(n)]

    cases: dict[str, Callable[[], float]] = {
        "call1": lambda: _time_unary(_identity, xs),
        "call2": lambda: _time_binary(_identity, ys, xs),
        "call0": lambda: _time_nullary(tuple, n),
        "atan2 [-3,3]^2": lambda: _time_binary(fdlibm.atan2, ys, xs),
        "math.atan2 [-3,3]^2": lambda: _time_binary(math.atan2, ys, xs),
    }
    for fname in ("sin", "cos"):
        for rname in ("[0,2pi]", "[-pi,pi]"):
            cases[f"{fname} {rname}"] = (lambda f, d: lambda: _time_unary(f, d))(getattr(fdlibm, fname), data[rname])
            cases[f"math.{fname} {rname}"] = (lambda f, d: lambda: _time_unary(f, d))(getattr(math, fname), data[rname])
    for rname in ("[0,pi]", "[-pi,pi]"):
        cases[f"tan {rname}"] = partial(_time_unary, fdlibm.tan, data[rname])
        cases[f"math.tan {rname}"] = partial(_time_unary, math.tan, data[rname])
    cases["atan [-3,3]"] = partial(_time_unary, fdlibm.atan, xs)
    cases["math.atan [-3,3]"] = partial(_time_unary, math.atan, xs)
    cases["acos [-1,1]"] = lambda: _time_unary(fdlibm.acos, data["[-1,1]"])
    cases["math.acos [-1,1]"] = lambda: _time_unary(math.acos, data["[-1,1]"])
    cases["log (0,1)"] = lambda: _time_unary(fdlibm.log, data["(0,1)"])
    cases["math.log (0,1)"] = lambda: _time_unary(math.log, data["(0,1)"])
    rnd = JavaRandom(8)
    cases["next_double"] = lambda: _time_nullary(rnd.next_double, n)
    cases["next_gaussian"] = lambda: _time_nullary(rnd.next_gaussian, n)
    cases["random.random"] = lambda: _time_nullary(rng.random, n)

    best = {k: math.inf for k in cases}
    for _ in range(args.repeat):
        for k, run in cases.items():
            best[k] = min(best[k], run())
    ns = {k: v / n * 1e9 for k, v in best.items()}

    print(f"Python {sys.version.split()[0]}; {n} calls per timing, best of {args.repeat} rounds; ns per call, "
          f"loop included (a trivial Python function: {ns['call1']:.0f} ns with 1 argument, "
          f"{ns['call2']:.0f} ns with 2)")
    print(f"{'function':16s} {'fdlibm':>8s} {'math':>8s} {'ratio':>6s}")
    for k in ["atan2 [-3,3]^2", "sin [0,2pi]", "sin [-pi,pi]", "cos [0,2pi]", "cos [-pi,pi]", "tan [0,pi]",
              "tan [-pi,pi]", "atan [-3,3]", "acos [-1,1]", "log (0,1)"]:
        mine, ref = ns[k], ns["math." + k]
        print(f"{k:16s} {mine:8.0f} {ref:8.0f} {mine / ref:6.1f}")
    nd, rr = ns["next_double"], ns["random.random"]
    print(f"{'next_double':16s} {nd:8.0f} {rr:8.0f} {nd / rr:6.1f}   (vs random.random)")
    print(f"{'next_gaussian':16s} {ns['next_gaussian']:8.0f}")


if __name__ == "__main__":
    main()
