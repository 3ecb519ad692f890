"""Faulty control systems (one module per class, as --path wants) and a small soccer scene."""

from __future__ import annotations

import contextlib
import io
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]

SCENE = """seed 3
timeout {timeout}
timestep 50
object EDU.gatech.cc.is.simulation.SocFieldSmallSim 0 0 0 0 x009000 x000000 0
object EDU.gatech.cc.is.simulation.GolfBallNoiseSim 0 0 0 0.02 xF0B000 x000000 3
robot EDU.gatech.cc.is.abstractrobot.SocSmallSim {west} -0.5 0 0 xEAEA00 xFFFFFF 1
robot EDU.gatech.cc.is.abstractrobot.SocSmallSim ControlSystemSS 0.5 0 0 xFF0000 x0000FF 2
"""

_HEAD = "import time\nfrom tbsim.kernel.control import ControlSystem\n\n\n"

CONTROLLERS = {
    "HugeHeading": "    def step(self):\n        self.robot.set_steer_heading(-1, 1e17)\n        return 0\n",
    "InfHeading": "    def step(self):\n        self.robot.set_steer_heading(-1, float('-inf'))\n        return 0\n",
    "NaNHeading": "    def step(self):\n        self.robot.set_steer_heading(-1, float('nan'))\n        return 0\n",
    "NaNSpeed": "    def step(self):\n        self.robot.set_speed(-1, float('nan'))\n        return 0\n",
    "Banana": "    def step(self):\n        return 'banana'\n",
    "ReturnsNone": "    def step(self):\n        pass\n",
    "Exit7": "    def step(self):\n        raise SystemExit(7)\n",
    "ExitInConfigure": "    def configure(self):\n        raise SystemExit(3)\n",
    "BadStr": ("    class Odd(Exception):\n        def __str__(self):\n            raise RuntimeError('no')\n\n"
               "    def step(self):\n        raise self.Odd()\n"),
    "Sleepy": ("    def step(self):\n        if self.robot.get_time() >= 100:\n"
               "            time.sleep(1e6)\n        return 0\n"),
    "Stubborn": ("    def step(self):\n        while True:\n            try:\n"
                 "                time.sleep(100)\n            except BaseException:\n"
                 "                pass\n"),
}


def write_team(directory: Path, name: str) -> None:
    (directory / f"{name}.py").write_text(f"{_HEAD}class {name}(ControlSystem):\n{CONTROLLERS[name]}")


def scene_with(directory: Path, west: str, timeout: int = 1000, name: str = "scene.dsc") -> Path:
    if west in CONTROLLERS:
        write_team(directory, west)
    path = directory / name
    path.write_text(SCENE.format(west=west, timeout=timeout))
    return path


def cli(*args: str) -> tuple[int, str, str]:
    """tbsim's main in this process: (status, stdout, stderr)."""
    from tbsim.cli import main

    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        try:
            status = main(list(args))
        except SystemExit as exc:  # argparse refusing an argument: its usage error, status 2
            status = int(exc.code or 0)
    return status, out.getvalue(), err.getvalue()


def cli_process(*args: str, timeout: float = 120) -> subprocess.CompletedProcess[str]:
    """tbsim in a child process (for what could end or hang the process)."""
    return subprocess.run([sys.executable, "-P", "-m", "tbsim", *args], capture_output=True, text=True,
                          cwd=ROOT, timeout=timeout)
