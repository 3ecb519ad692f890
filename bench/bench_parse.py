"""Parse-time figures for the .dsc reader (issue 2, item 7). Prints figures; asserts nothing.

    python3 bench/bench_parse.py [--repeat N]

* the largest corpus file (2,013 lines) and the stock robocup.dsc: best of N parses, and the
  first load in a fresh interpreter (which includes building the lark parser once);
* generated files of 25,000 / 50,000 / 100,000 lines, made by repeating the stock robocup.dsc
  (comments, blank lines, two-line statements), to show that the time per line stays flat;
* the same sizes with a `define` at the top, which sends pass 1 down its token-by-token path;
* files with a statement on every line (the worst case per line).

Times are CPU seconds of this process (time.process_time), best of N.
"""

from __future__ import annotations

import argparse
import subprocess
import sys
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO))

from tbsim.dsc import parse_text  # noqa: E402
from tbsim.dsc.grammar import statement_parser  # noqa: E402

CORPUS_LARGEST = (
    REPO.parent
    / "shared/corpus/dsc/randazzogae__Robotica_2022"
    / "Domains__ES4_AIRPORT_LIGHT__Airport_light__BACKUP__airportA.dsc"
)
STOCK = REPO / "descriptions" / "robocup.dsc"


def read(path: Path) -> str:
    return path.read_bytes().decode("latin-1")


def best_of(text: str, repeat: int) -> float:
    """Best CPU time of ``repeat`` parses (CPU time, so that other processes on a shared
    machine disturb the figure less than they disturb wall-clock time)."""
    best = float("inf")
    for _ in range(repeat):
        start = time.process_time()
        parse_text(text, "bench.dsc")
        best = min(best, time.process_time() - start)
    return best


def generated(lines: int, with_define: bool) -> str:
    """The stock file's text repeated to ``lines`` lines (robots and objects, comments and all)."""
    unit = read(STOCK).splitlines()
    body = [line for line in unit if not line.lstrip().lower().startswith(("seed", "bounds"))]
    out = ["bounds -1.47 1.47 -.8625 .8625", "seed 3"]
    if with_define:
        out.append('define ball "EDU.gatech.cc.is.simulation.GolfBallNoiseSim"')
    while len(out) < lines:
        out.extend(body)
    return "\n".join(out[:lines]) + "\n"


def dense(lines: int) -> str:
    """Every line a statement: the worst case per line (about 10 tokens on each)."""
    robot = "robot EDU.gatech.cc.is.abstractrobot.SocSmallSim AIKHomoG -.15 .5 0 xEAEA00 xFFFFFF 1"
    wall = (
        "linearobject EDU.cmu.cs.coral.simulation.LinearObstacleSim"
        " -9.92 -9.97 10.03 -9.97 0.1 X808080 X808080 1"
    )
    return "\n".join(robot if i % 2 else wall for i in range(lines)) + "\n"


def cold_process_ms(path: Path) -> tuple[float, float]:
    """(import tbsim.dsc, first load) in a fresh interpreter, in ms: what `tbsim check` pays."""
    code = (
        "import time; t0 = time.perf_counter(); from tbsim.dsc import load; "
        "t1 = time.perf_counter(); load(%r); t2 = time.perf_counter(); "
        "print(1000 * (t1 - t0), 1000 * (t2 - t1))" % str(path)
    )
    out = subprocess.run(
        [sys.executable, "-c", code], cwd=REPO, capture_output=True, text=True, check=True
    ).stdout.split()
    return float(out[0]), float(out[1])


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=5)
    args = parser.parse_args()

    start = time.perf_counter()
    statement_parser()
    print(
        "building the lark parser (once per process):"
        f" {1000 * (time.perf_counter() - start):.1f} ms"
    )

    if CORPUS_LARGEST.exists():
        runs = [cold_process_ms(CORPUS_LARGEST) for _ in range(3)]
        imp, first = min(runs, key=lambda r: r[1])
        print(
            f"fresh process, largest corpus file: import tbsim.dsc {imp:.1f} ms,"
            f" first load {first:.1f} ms (wall clock, includes building the parser)"
        )
    for label, path in (("largest corpus file", CORPUS_LARGEST), ("stock robocup.dsc", STOCK)):
        if not path.exists():
            print(f"{label}: {path} not found, skipped")
            continue
        text = read(path)
        n_lines = len(text.splitlines())
        print(
            f"{label} ({n_lines} lines):"
            f" {1000 * best_of(text, args.repeat):.2f} ms (best of {args.repeat})"
        )

    print("generated files, a statement on every line:")
    for lines in (25_000, 50_000, 100_000):
        text = dense(lines)
        seconds = best_of(text, max(1, args.repeat // 2))
        print(f"  {lines:>7} lines: {seconds:.3f} s  ({1e6 * seconds / lines:.1f} us/line)")

    for with_define in (False, True):
        path_name = (
            "token-by-token pass 1 (file has a define)" if with_define else "line-copying pass 1"
        )
        print(f"generated files, {path_name}:")
        for lines in (25_000, 50_000, 100_000):
            text = generated(lines, with_define)
            seconds = best_of(text, max(1, args.repeat // 2))
            scene = parse_text(text, "bench.dsc")
            print(
                f"  {lines:>7} lines, {len(scene.entities):>6} entities: {seconds:.3f} s"
                f"  ({1e6 * seconds / lines:.1f} us/line)"
            )


if __name__ == "__main__":
    main()
