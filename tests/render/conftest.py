"""Fixtures for the drawing, recording and viewer tests.

* ``small_scene``: writes a short soccer .dsc (the stock field, corners and ball, GoToBall on both
  sides unless told otherwise) so runs take a fraction of a second.
* ``broken_team``: a ``--path`` directory with a control system that raises at a given step.
* ``xdisplay``: a virtual X display (Xvfb on a free display number, started for the session and
  stopped after it), exported as DISPLAY; tests needing it skip cleanly when Xvfb or tkinter is
  missing.
"""

from __future__ import annotations

import os
import shutil
import subprocess
import time
from pathlib import Path

import pytest


REPO = Path(__file__).resolve().parents[2]
STOCK_DSC = REPO / "descriptions" / "robocup.dsc"

_SCENE = """\
bounds -1.47 1.47 -.8625 .8625
seed 3
timeout {timeout}
timestep 50
background x009000
{extra}
object EDU.gatech.cc.is.simulation.SocFieldSmallSim 0 0 0 0 x009000 x000000 0
object EDU.gatech.cc.is.simulation.ObstacleInvisibleSim 2.047 1.4396 0 1.0 x000000 x000000 0
object EDU.gatech.cc.is.simulation.ObstacleInvisibleSim -2.047 1.4396 0 1.0 x000000 x000000 0
object EDU.gatech.cc.is.simulation.ObstacleInvisibleSim 2.047 -1.4396 0 1.0 x000000 x000000 0
object EDU.gatech.cc.is.simulation.ObstacleInvisibleSim -2.047 -1.4396 0 1.0 x000000 x000000 0
object EDU.gatech.cc.is.simulation.GolfBallNoiseSim 0 0 0 0.02 xF0B000 x000000 3
robot EDU.gatech.cc.is.abstractrobot.SocSmallSim {west} -1.2 0 0 xEAEA00 xFFFFFF 1
robot EDU.gatech.cc.is.abstractrobot.SocSmallSim {west} -.5 0 0 xEAEA00 xFFFFFF 1
robot EDU.gatech.cc.is.abstractrobot.SocSmallSim {east} 1.2 0 0 xFF0000 x0000FF 2
robot EDU.gatech.cc.is.abstractrobot.SocSmallSim {east} .5 0 0 xFF0000 x0000FF 2
"""

_BROKEN = '''
from tbsim.kernel.control import OK, ControlSystem


class Broken(ControlSystem):
    """Plays like GoToBall, then raises at step {step} of the robot's own count."""

    robot_kind = "SocSmall"

    def configure(self):
        self.n = 0

    def step(self):
        self.n += 1
        if self.n == {step}:
            raise RuntimeError("deliberate failure for the viewer test")
        robot = self.robot
        ts = robot.get_time()
        robot.set_steer_heading(ts, robot.get_ball(ts).t)
        robot.set_speed(ts, 1.0)
        return OK
'''


@pytest.fixture
def small_scene(tmp_path):
    """``small_scene(timeout=2000, west="GoToBall", east="GoToBall", extra="")`` -> path."""

    def make(timeout: int = 2000, west: str = "GoToBall", east: str = "GoToBall", extra: str = "",
             name: str = "small.dsc") -> str:
        path = tmp_path / name
        path.write_text(_SCENE.format(timeout=timeout, west=west, east=east, extra=extra))
        return str(path)

    return make


@pytest.fixture
def broken_team(tmp_path):
    """``broken_team(step)`` -> a --path directory whose ``Broken`` raises at that step."""

    def make(step: int = 5) -> str:
        d = tmp_path / "teams"
        d.mkdir(exist_ok=True)
        (d / "Broken.py").write_text(_BROKEN.format(step=step))
        return str(d)

    return make


def _free_display() -> int:
    for n in range(90, 190):
        if not os.path.exists(f"/tmp/.X{n}-lock") and not os.path.exists(f"/tmp/.X11-unix/X{n}"):
            return n
    raise RuntimeError("no free X display number")


@pytest.fixture(scope="session")
def xdisplay():
    """A running Xvfb display name (``:N``); DISPLAY is set to it for the session."""
    try:
        import tkinter  # noqa: F401
    except ImportError:
        pytest.skip("tkinter is not available")
    xvfb = shutil.which("Xvfb")
    if xvfb is None:
        pytest.skip("Xvfb is not installed (apt-get install xvfb)")
    proc = None
    for _ in range(3):
        n = _free_display()
        proc = subprocess.Popen([xvfb, f":{n}", "-screen", "0", "1024x768x24", "-nolisten", "tcp"],
                                stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        deadline = time.monotonic() + 10.0
        while time.monotonic() < deadline and proc.poll() is None:
            if os.path.exists(f"/tmp/.X11-unix/X{n}"):
                break
            time.sleep(0.05)
        if proc.poll() is None and os.path.exists(f"/tmp/.X11-unix/X{n}"):
            break
        proc.kill()
        proc.wait()
        proc = None
    if proc is None:
        pytest.skip("Xvfb would not start")
    old = os.environ.get("DISPLAY")
    os.environ["DISPLAY"] = f":{n}"
    try:
        yield f":{n}"
    finally:
        if old is None:
            os.environ.pop("DISPLAY", None)
        else:
            os.environ["DISPLAY"] = old
        proc.terminate()
        try:
            proc.wait(timeout=5)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait()
