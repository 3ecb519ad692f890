"""A longer fuzzing run of the .dsc reader and loader than CI's, with counts per outcome class.

    python bench/fuzz_dsc.py [--examples N] [--seed S] [--corpus DIR]... [--run-share F] [--save DIR]

Uses the generators of tests/fuzz/dscgen.py: grammar-aware scenes, and byte mutations of the
checkout's .dsc files plus every .dsc under each --corpus DIR. Each input goes through
``tbsim check`` in this process (a share --run-share of them also through a 200 ms ``tbsim
run``), bounded by dscgen.HANG_S seconds. Prints the inputs tried and the outcomes per generator;
any crash, hang or undocumented exit status is saved under --save (default: crashers-found/) to
be added to tests/fuzz/crashers/. Exits 1 if there was any.
"""

from __future__ import annotations

import argparse
import hashlib
import sys
import tempfile
import time
from collections import Counter
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tests" / "fuzz"))
sys.path.insert(0, str(ROOT))

from hypothesis import HealthCheck, given, seed, settings  # noqa: E402

import dscgen  # noqa: E402


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--examples", type=int, default=2000, help="inputs per generator")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--corpus", action="append", default=[], help="more .dsc files to mutate")
    ap.add_argument("--run-share", type=float, default=0.1, help="share also run for 200 ms")
    ap.add_argument("--save", default="crashers-found")
    args = ap.parse_args()
    seeds = [p.read_bytes() for p in dscgen.seed_files(args.corpus)]
    print(f"seed files: {len(seeds)}")
    every = round(1 / args.run_share) if args.run_share > 0 else 0
    bad = 0
    work = Path(tempfile.mkdtemp(prefix="tbsim-fuzz-"))
    for name, strategy in (("grammar", dscgen.scenes()), ("mutation", dscgen.mutants(seeds))):
        counts: Counter[str] = Counter()
        t0 = time.perf_counter()
        n = [0]

        @seed(args.seed)
        @settings(max_examples=args.examples, deadline=None, database=None,
                  suppress_health_check=list(HealthCheck))
        @given(data=strategy)
        def one(data: bytes) -> None:
            nonlocal bad
            n[0] += 1
            path = work / "fuzz.dsc"
            path.write_bytes(data)
            commands = ["check"] + (["run"] if every and n[0] % every == 0 else [])
            for command in commands:
                outcome, text = dscgen.survive(path, command)
                key = outcome if not outcome.startswith("crash") else "crash"
                counts[f"{command}: {key}"] += 1
                if outcome not in dscgen.CLEAN.values():
                    bad += 1
                    out = Path(args.save)
                    out.mkdir(exist_ok=True)
                    digest = hashlib.sha256(data).hexdigest()[:12]
                    (out / f"{name}-{digest}.dsc").write_bytes(data)
                    (out / f"{name}-{digest}.txt").write_text(f"{command}: {outcome}\n{text[-4000:]}")

        one()
        secs = time.perf_counter() - t0
        print(f"{name}: {n[0]} inputs in {secs:.0f} s")
        for key, value in sorted(counts.items()):
            print(f"  {key:40s} {value}")
    print(f"crashes, hangs or undocumented exits: {bad}" + (f" (saved in {args.save}/)" if bad else ""))
    return 1 if bad else 0


if __name__ == "__main__":
    raise SystemExit(main())
