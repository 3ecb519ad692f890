"""Per-call cost of tbsim's fdlibm, pure Python and compiled, against the C library (:mod:`math`).

Run from the checkout: ``python3 bench/bench_jmath.py [--n N] [--repeat R]``. Argument ranges are
the simulator's typical ones (spec §0.5): atan2 of y, x in [-3, 3]; sin/cos of angles in [0, 2π]
and [-π, π]; tan in [0, π] (segment objects take tan(atan(m) + π/2)) and [-π, π]; atan in [-3, 3];
acos in [-1, 1]; log of nextGaussian's s in (0, 1). Prints nanoseconds per call, loop included (the
cost of calling a trivial Python function is printed for scale), for the pure-Python port
(:mod:`tbsim.jmath.fdlibm_py`), the compiled extension when the install has it (see
:mod:`tbsim.jmath._selftest`; ``nan`` otherwise) and :mod:`math`; then JavaRandom, which uses whichever
fdlibm :mod:`tbsim.jmath.fdlibm` exports. Every case is timed once per round for R rounds and its
best round counts (robust against other processes).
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

from tbsim import jmath  # noqa: E402
from tbsim.jmath import _selftest, fdlibm_py  # noqa: E402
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

    compiled = _selftest.load_compiled()
    impls = {"python": fdlibm_py, "math": math}
    if compiled is not None:
        impls["compiled"] = compiled
    data["[-3,3]"] = xs

    cases: dict[str, Callable[[], float]] = {
        "call1": lambda: _time_unary(_identity, xs),
        "call2": lambda: _time_binary(_identity, ys, xs),
        "call0": lambda: _time_nullary(tuple, n),
    }
    rows = ["atan2 [-3,3]^2"]
    for impl, mod in impls.items():
        cases[f"{impl}:atan2 [-3,3]^2"] = partial(_time_binary, mod.atan2, ys, xs)
    unary = [("sin", "[0,2pi]"), ("sin", "[-pi,pi]"), ("cos", "[0,2pi]"), ("cos", "[-pi,pi]"), ("tan", "[0,pi]"),
             ("tan", "[-pi,pi]"), ("atan", "[-3,3]"), ("acos", "[-1,1]"), ("log", "(0,1)")]
    for fname, rname in unary:
        rows.append(f"{fname} {rname}")
        for impl, mod in impls.items():
            cases[f"{impl}:{fname} {rname}"] = partial(_time_unary, getattr(mod, fname), data[rname])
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
    print(f"compiled fdlibm: {_selftest.status}")
    has_c = "compiled" in impls
    print(f"{'function':16s} {'python':>8s} {'compiled':>8s} {'math':>8s} {'py/math':>7s} {'c/math':>6s} {'py/c':>5s}")
    for k in rows:
        py, ref = ns["python:" + k], ns["math:" + k]
        c = ns["compiled:" + k] if has_c else math.nan
        print(f"{k:16s} {py:8.0f} {c:8.0f} {ref:8.0f} {py / ref:7.1f} {c / ref:6.1f} {py / c:5.1f}")
    print(f"JavaRandom below uses the {jmath.implementation()} fdlibm log")
    nd, rr = ns["next_double"], ns["random.random"]
    print(f"{'next_double':16s} {nd:8.0f} {rr:8.0f} {nd / rr:6.1f}   (vs random.random)")
    print(f"{'next_gaussian':16s} {ns['next_gaussian']:8.0f}")


if __name__ == "__main__":
    main()
