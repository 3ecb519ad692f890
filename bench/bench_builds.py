"""Whole-process speed of the compiled and the pure-Python build, as ratios to the yardstick and to Java.

    python bench/bench_builds.py [--tbsim PATH] [--yardstick PATH] [--repeat 3]

For each 12,001-step game (the stock AIKHomoG vs SchemaDemo, BasicTeam vs BasicTeam, idle robots)
and each build (as installed, then ``TBSIM_PURE_PYTHON=1``), each round times the pure-Python
yardstick (``../shared/bench/yardstick.py`` beside the checkout) and then the game, so that the
shared machine's speed cancels out; the median ratio is printed beside Java TeamBots' ratio to the
same yardstick (stock 1.94, BasicTeam 1.64, idle 0.94: ``../shared/bench/README.md``). Below 1.0×
Java is faster than Java. Also prints the CPU seconds of the median round. Prints figures; asserts
nothing.
"""

from __future__ import annotations

import argparse
import os
import re
import resource
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
JAVA = {"AIKHomoG-SchemaDemo": 1.94, "BasicTeam-BasicTeam": 1.64, "idle": 0.94}
IDLE = '''from tbsim.kernel.control import OK, ControlSystem


class Idle(ControlSystem):
    robot_kind = "SocSmall"

    def step(self):
        return OK
'''


def timed(cmd: list[str], env: dict[str, str]) -> tuple[float, float]:
    """Wall seconds and child CPU seconds of one process."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t = time.perf_counter()
    out = subprocess.run(cmd, capture_output=True, env=env, check=False)
    wall = time.perf_counter() - t
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    if out.returncode:
        sys.exit(f"failed: {' '.join(cmd)}\n{out.stderr.decode()[-400:]}")
    return wall, (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--tbsim", default=shutil.which("tbsim") or "tbsim")
    ap.add_argument("--yardstick", default=str(ROOT.parent / "shared" / "bench" / "yardstick.py"))
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--builds", default="compiled,pure", help="comma-separated: compiled, pure")
    a = ap.parse_args()
    if not os.path.isfile(a.yardstick):
        sys.exit(f"no yardstick at {a.yardstick} (pass --yardstick)")
    tmp = Path(tempfile.mkdtemp())
    stock = ROOT / "descriptions" / "robocup.dsc"
    text = stock.read_text(encoding="latin-1")
    robot = re.compile(r"^(\s*robot\s+\S+\s+)(\S+)", re.M)
    (tmp / "bb.dsc").write_text(robot.sub(r"\1BasicTeam", text), encoding="latin-1")
    (tmp / "idle.dsc").write_text(robot.sub(r"\1Idle", text), encoding="latin-1")
    (tmp / "Idle.py").write_text(IDLE)
    games = {"AIKHomoG-SchemaDemo": (stock, []), "BasicTeam-BasicTeam": (tmp / "bb.dsc", []),
             "idle": (tmp / "idle.dsc", ["--path", str(tmp)])}
    base = dict(os.environ)
    base.pop("PYTHONDONTWRITEBYTECODE", None)
    for build in a.builds.split(","):
        env = {**base, "TBSIM_PURE_PYTHON": "1" if build == "pure" else ""}
        shown = subprocess.run([a.tbsim, "--version"], capture_output=True, text=True, env=env).stdout
        print(f"== {shown.splitlines()[0] if shown else a.tbsim}")
        for name, (path, extra) in games.items():
            rounds = []
            for _ in range(a.repeat):
                y, _cpu = timed([sys.executable, a.yardstick], env)
                g, cpu = timed([a.tbsim, "run", str(path), "--quiet", *extra], env)
                rounds.append((g / y, g, cpu))
            ratio, wall, cpu = sorted(rounds)[len(rounds) // 2]
            print(f"  {name:20s} {ratio:5.2f}x yardstick = {ratio / JAVA[name]:.2f}x Java "
                  f"(median round: {wall:.2f} s wall, {cpu:.2f} s CPU; ratios "
                  f"{min(r for r, _, _ in rounds):.2f}-{max(r for r, _, _ in rounds):.2f} over {a.repeat})")


if __name__ == "__main__":
    main()
