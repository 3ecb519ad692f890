"""CaptureSim's differences from SimpleN150Sim, the registrations, the report lines and the CLI."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from tbsim import dsc
from tbsim.cli import main
from tbsim.controllers.ctf.capture import CaptureBlue, CaptureRed, HarrassBlue
from tbsim.ctf.builtins import tbsim_report_lines
from tbsim.ctf.robot import CaptureSim
from tbsim.errors import TbsimError
from tbsim.geometry.vec2 import Vec2
from tbsim.kernel import Kernel
from tbsim.plugins import build_registry

DATA = Path(__file__).parent / "data"
CAPTURE = "EDU.gatech.cc.is.abstractrobot.CaptureSim"
HEAD = "bounds -15 15 -10 10\nseed 3\ntimestep 100\ntimeout 2000\n"


def _kernel(text: str) -> Kernel:
    return Kernel(dsc.parse_text(text, "scenes/ctf.dsc"), math="exact")


def _class(factory):
    """The class a registered factory makes (built-ins register lazy factories)."""
    return factory.resolve() if hasattr(factory, "resolve") else factory


def test_java_names_and_bare_aliases_are_registered():
    reg = build_registry()
    assert _class(reg.lookup("robot", CAPTURE)) is CaptureSim
    assert _class(reg.lookup("robot", "CaptureSim")) is CaptureSim
    for name, cls in (("capturered", CaptureRed), ("captureblue", CaptureBlue),
                      ("harrassblue", HarrassBlue)):
        assert _class(reg.lookup("control", name)) is cls
        assert _class(reg.lookup("control", "CTF." + name)) is cls
    assert _class(reg.lookup("control", "ControlSystemCapture")) is not None


def test_vision_reaches_30_m_within_the_turret_s_field_of_view():
    text = (HEAD + f"robot {CAPTURE} ControlSystemCapture -10 0 0 x000000 xFF0000 2\n"
            + "object EDU.gatech.cc.is.simulation.AttractorFlagSim 14.5 1 0 0.5 xFF3333 x000000 0\n"
            + "object EDU.gatech.cc.is.simulation.AttractorFlagSim -14.5 1 0 0.5 xFF3333 x000000 0\n")
    k = _kernel(text)
    k.start_trial()
    robot = k.world.robots[0]
    seen = robot.get_visual_objects(-1, 0)
    assert [(v.x, v.y) for v in seen] == [(24.5, 1.0)]  # 24.5 m ahead; the one behind is not seen


def test_terrain_does_not_slow_a_capture_robot():
    text = (HEAD + f"robot {CAPTURE} ControlSystemCapture 0 0 0 x000000 xFF0000 2\n"
            + "object EDU.cmu.cs.coral.simulation.SlowTerrainSim 0 0 0 3 x999999 x000000 9\n")
    k = _kernel(text)
    k.start_trial()
    robot = k.world.robots[0]
    robot.set_speed(0, 1.0)
    k.step()
    k.step()
    k.step()
    assert robot.last_traversability == 1.0
    assert robot.x == pytest.approx(3 * 0.508 * 0.1)


def test_reset_position_sets_x_twice():
    robot = CaptureSim()
    robot.init(1.0, 2.0, 0.0, 0.0, 0, 0, 2, 0, 0)
    robot.reset_position(Vec2(5.0, 7.0))
    assert (robot.x, robot.y) == (7.0, 2.0)


def test_no_vision_arc_is_drawn():
    class Canvas:
        def __init__(self):
            self.calls = []

        def __getattr__(self, name):
            return lambda *a, **k: self.calls.append(name)

    robot = CaptureSim()
    robot.init(0.0, 0.0, 0.0, 0.0, 0xFF0000, 0, 2, 0, 0)
    canvas = Canvas()
    robot.draw(canvas)
    assert canvas.calls == ["circle", "line", "line"]  # body, turret, steering


def test_a_capture_team_refuses_another_robot():
    text = HEAD + "robot EDU.gatech.cc.is.abstractrobot.MultiForageN150Sim capturered 0 0 0 x0 x0 2\n"
    with pytest.raises(TbsimError):
        _kernel(text).start_trial()


def test_report_lines():
    report = {"ctf": {
        "teams": [
            {"vision_class": 2, "robots": [2, 3], "controls": ["capturered", "capturered"],
             "rewards": 3, "picked_up": 4, "put_down": 3},
            {"vision_class": 5, "robots": [5, 6], "controls": ["captureblue", "harrassblue"],
             "rewards": 1, "picked_up": 1, "put_down": 1},
        ],
        "flags_in_play": {"0": 6, "1": 9},
        "rewards": [],
    }}
    assert tbsim_report_lines(report) == [
        "capture the flag: team 2 (capturered): 3 rewarded deliveries, 4 flags picked up, 3 put down",
        "capture the flag: team 5 (captureblue, harrassblue): 1 rewarded deliveries, "
        "1 flags picked up, 1 put down",
        "capture the flag: flags still in play: class 0: 6, class 1: 9",
    ]
    assert tbsim_report_lines({"west": 0, "east": 1}) is None


def test_tbsim_run_with_a_5000_ms_timeout(capsys):
    assert main(["run", str(DATA / "basic.dsc"), "--timeout", "5000", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    trial = out["trials"][0]
    assert (trial["steps"], trial["sim_time_ms"]) == (26, 5000)  # 200 ms steps (maxtimestep)
    ctf = trial["ctf"]
    assert [t["robots"] for t in ctf["teams"]] == [[2, 3, 4], [5, 6, 7]]
    assert ctf["flags_in_play"] == {"0": 10, "1": 10}
    assert main(["run", str(DATA / "basic.dsc"), "--timeout", "5000"]) == 0


def test_the_seeded_math_random_makes_runs_reproducible():
    """Without a given stream, the run's Math.random() stand-in comes from the run seed."""

    def positions(seed: int) -> list[tuple[float, float, float]]:
        k = Kernel(dsc.load(str(DATA / "basic.dsc")), math="exact", seed=seed, timeout=20000)
        k.run()
        return [(r.x, r.y, r.turret) for r in k.world.robots]

    first = positions(-1)
    assert positions(-1) == first
    assert positions(7) != first
