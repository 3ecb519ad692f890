"""Start-up figures of ``tbsim run`` (issue 14: the idle game ≤ 0.5× Java), as ratios to the yardstick.

    python bench/bench_startup.py [--tbsim PATH] [--yardstick PATH] [--repeat 5]

Each round times the pure-Python yardstick (``../shared/bench/yardstick.py`` beside the checkout),
then, in fresh processes of the interpreter that runs this script (bytecode caching on, as a user's
machine has it):

* the phases of a start-up, one after the other in one process: importing the command line
  (``tbsim.cli`` and ``tbsim.commands.run``), reading the stock ``robocup.dsc`` (importing the reader
  and lark, building the parser, parsing), filling the registry (built-in plugins, entry points),
  and building and running a 50 ms game;
* whole ``tbsim run`` processes: the stock scene for 50 ms (start-up alone) and the idle game
  (robots whose control system does nothing, 12,001 steps), beside Java's ratios from
  ``../shared/bench/README.md`` (idle 0.94; Java's start-up alone ≈ 0.32 s ≈ 0.53 of a 0.6 s yardstick).

Prints medians over the rounds (for whole processes also the ratio of CPU seconds, which a loaded
machine disturbs less than wall time), and whether numpy was imported; asserts nothing.
"""

from __future__ import annotations

import argparse
import json
import os
import re
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from bench_builds import IDLE, JAVA, timed  # the same idle team and process timer

ROOT = Path(__file__).resolve().parents[1]
JAVA_IDLE = JAVA["idle"]
PHASES = '''
import json, sys, time
t0 = time.perf_counter()
import tbsim.cli, tbsim.commands.run
t1 = time.perf_counter()
from tbsim import dsc
scene = dsc.load(sys.argv[1])
t2 = time.perf_counter()
from tbsim.plugins import build_registry, make_plugin_manager
pm = make_plugin_manager()
registry = build_registry(pm)
t3 = time.perf_counter()
from tbsim.kernel.kernel import Kernel
Kernel(scene, registry=registry, plugin_manager=pm, timeout=50).run()
t4 = time.perf_counter()
print(json.dumps({"import": t1 - t0, "parse": t2 - t1, "registry": t3 - t2, "game 50 ms": t4 - t3,
                  "numpy": "numpy" in sys.modules}))
'''


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--tbsim", default=shutil.which("tbsim") or "tbsim")
    ap.add_argument("--yardstick", default=str(ROOT.parent / "shared" / "bench" / "yardstick.py"))
    ap.add_argument("--repeat", type=int, default=5)
    a = ap.parse_args()
    if not os.path.isfile(a.yardstick):
        sys.exit(f"no yardstick at {a.yardstick} (pass --yardstick)")
    tmp = Path(tempfile.mkdtemp())
    stock = ROOT / "descriptions" / "robocup.dsc"
    robot = re.compile(r"^(\s*robot\s+\S+\s+)(\S+)", re.M)
    (tmp / "idle.dsc").write_text(robot.sub(r"\1Idle", stock.read_text(encoding="latin-1")),
                                  encoding="latin-1")
    (tmp / "Idle.py").write_text(IDLE)
    env = dict(os.environ)
    env.pop("PYTHONDONTWRITEBYTECODE", None)
    phases_cmd = [sys.executable, "-c", PHASES, str(stock)]
    subprocess.run(phases_cmd, capture_output=True, env=env, check=False)  # write the bytecode
    figures: dict[str, list[float]] = {}
    cpu: dict[str, list[float]] = {}
    numpy = False
    whole = {
        "python -c pass": [sys.executable, "-c", "pass"],
        "tbsim run robocup.dsc --timeout 50": [a.tbsim, "run", str(stock), "--quiet", "--timeout", "50"],
        "tbsim run idle.dsc (12,001 steps)": [a.tbsim, "run", str(tmp / "idle.dsc"), "--quiet",
                                              "--path", str(tmp)],
    }
    for _ in range(a.repeat):
        y, ycpu = timed([sys.executable, a.yardstick], env)
        figures.setdefault("yardstick (s)", []).append(y)
        cpu.setdefault("yardstick (s)", []).append(ycpu)
        out = subprocess.run(phases_cmd, capture_output=True, text=True, env=env, check=True)
        phases = json.loads(out.stdout.splitlines()[-1])
        found = phases.pop("numpy")
        numpy = numpy or found
        for name, seconds in phases.items():
            figures.setdefault(name, []).append(seconds / y)
        for name, cmd in whole.items():
            seconds, cpu_seconds = timed(cmd, env)
            figures.setdefault(name, []).append(seconds / y)
            cpu.setdefault(name, []).append(cpu_seconds / ycpu)
    shown = subprocess.run([a.tbsim, "--version"], capture_output=True, text=True, env=env).stdout
    print(f"== {shown.splitlines()[0] if shown else a.tbsim}; median of {a.repeat} rounds;"
          f" load average {os.getloadavg()[0]:.2f}")
    ystick = statistics.median(figures.pop("yardstick (s)"))
    print(f"yardstick: {ystick:.3f} s wall, {statistics.median(cpu.pop('yardstick (s)')):.3f} s CPU")
    print("in one process (ratio to the yardstick):")
    for name in ("import", "parse", "registry", "game 50 ms"):
        print(f"  {name:12s} {statistics.median(figures.pop(name)):.3f}")
    print("whole processes (ratio to the yardstick: wall, and CPU seconds to CPU seconds):")
    for name, ratios in figures.items():
        r = statistics.median(ratios)
        java = f"  = {r / JAVA_IDLE:.2f}x Java" if "idle" in name else ""
        print(f"  {name:36s} {r:.3f}{java}   CPU {statistics.median(cpu[name]):.3f}")
    print(f"numpy imported by the soccer start-up: {numpy}")


if __name__ == "__main__":
    main()
