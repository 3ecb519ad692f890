"""The stock forage teams and their loading (forage spec §1.8, §5, §6): step 0, a delivery, names."""

from __future__ import annotations

from pathlib import Path

import pytest

from tbsim import dsc
from tbsim.controllers.forage.aaai97 import ForageAAAI97
from tbsim.controllers.forage.forage import Forage
from tbsim.controllers.walls.schemademo import SchemaDemo as WallsSchemaDemo
from tbsim.controllers.soccer.schemademo import SchemaDemo
from tbsim.errors import TbsimError
from tbsim.kernel import Kernel

N150 = "EDU.gatech.cc.is.abstractrobot.MultiForageN150Sim"
HEAD = "bounds -5 5 -5 5\nseed 3\ntimestep 100\ntimeout 30000\n"
ONE_TARGET = (
    HEAD
    + f"robot {N150} forage 2.0 0 3.14159 x000000 xFF0000 2\n"
    + "object EDU.gatech.cc.is.simulation.AttractorSim 1.3 0.0 0 0.0762 x0000FF x000000 0\n"
)


def _kernel(text, name="scenes/test.dsc", **kw):
    return Kernel(dsc.parse_text(text, name), **kw)


def test_forage_step_zero_commands_close_the_gripper():
    k = _kernel(ONE_TARGET.replace("3.14159", "0"))
    k.start_trial()
    robot = k.world.robots[0]
    assert isinstance(k.world.controllers[0], Forage)
    assert robot.base_speed == 0.20320000000000002
    assert robot.obstacle_range == 3.0
    assert not robot.gripper_closed  # opened in configure
    k.step()
    assert (robot.desired_heading, robot.desired_speed, robot.desired_turret_heading) == (0.0, 1.0, 0.0)
    assert robot.gripper_closed  # fingers 0.0 at step 0
    assert robot.display_string == "wander"
    k.step()
    assert not robot.gripper_closed  # state 0 opens


def test_forage_picks_up_and_delivers_home():
    result = _kernel(ONE_TARGET).run()
    forage = result.trials[0].report["forage"]
    assert forage["picked_up"] == {"AttractorSim": 1}
    assert forage["delivered"] == {"AttractorSim": 1}
    assert forage["remaining"] == {}
    pick, drop = forage["events"]
    assert (pick["event"], drop["event"]) == ("pick_up", "put_down")
    assert pick["robot"] == drop["robot"] == 0
    assert (drop["x"] ** 2 + drop["y"] ** 2) ** 0.5 < 0.4 + 0.247 + 1e-9
    again = _kernel(ONE_TARGET).run().trials[0].report["forage"]
    assert again == forage  # seeded: reproducible


def test_the_scene_directory_selects_the_aaai97_team():
    text = HEAD + f"robot {N150} forage 0 -1.5 0 x000000 xFF0000 2\n"
    k = _kernel(text, "Domains/ForageAAAI97/forage.dsc")
    k.start_trial()
    assert isinstance(k.world.controllers[0], ForageAAAI97)
    k = _kernel(text, "elsewhere/forage.dsc")
    k.start_trial()
    assert isinstance(k.world.controllers[0], Forage)


def test_aaai97_step_zero_and_delivery_at_the_doors():
    text = (
        HEAD
        + f"robot {N150} forage 0 -1.5 0 x000000 xFF0000 2\n"
        + "object EDU.gatech.cc.is.simulation.ObstacleSim 0 0.4 0 0.40 x0000FF x000000 4\n"
        + "object EDU.gatech.cc.is.simulation.ObstacleSim 0 -0.4 0 0.40 xFFA000 x000000 3\n"
        + "object EDU.gatech.cc.is.simulation.AttractorSim 0.9 -1.5 0 0.0762 x0000FF x000000 0\n"
    ).replace("timeout 30000", "timeout 60000")
    k = _kernel(text, "Domains/ForageAAAI97/forage.dsc")
    k.start_trial()
    robot = k.world.robots[0]
    assert robot.trigger_mode  # configure arms the gripper
    k.step()
    assert not robot.trigger_mode and robot.gripper_closed  # fingers 0.0 at step 0
    k.run_trial()
    events = k.end_trial().report["forage"]["events"]
    assert [e["event"] for e in events] == ["pick_up", "put_down"]
    drop = events[1]
    # channel 0 goes to home base 0 and is dropped when docked against door 3 at (0, −0.4)
    assert (drop["x"] ** 2 + (drop["y"] + 0.4) ** 2) ** 0.5 < 0.4 + 0.247 + 0.2


def test_a_bare_name_falls_back_to_the_domain_class_that_fits_the_robot():
    text = HEAD + f"robot {N150} SchemaDemo 0 0 0 x000000 xFF0000 2\n"
    k = _kernel(text)
    k.start_trial()
    assert isinstance(k.world.controllers[0], WallsSchemaDemo)
    soccer = dsc.load(str(Path(__file__).resolve().parents[2] / "descriptions" / "robocup.dsc"))
    k = Kernel(soccer, timeout=100)
    k.start_trial()
    assert any(isinstance(c, SchemaDemo) for c in k.world.controllers)


@pytest.mark.parametrize(
    "robot_class, control, ok",
    [
        (N150, "AIKHomoG", False),  # a SocSmall team
        ("EDU.gatech.cc.is.abstractrobot.SimpleN150Sim", "forage", False),  # not a MultiForageN150
        (N150, "ControlSystemSN150", True),
        ("EDU.gatech.cc.is.abstractrobot.SimpleN150Sim", "ControlSystemSN150", True),
        (N150, "ControlSystemMFN150", True),
    ],
)
def test_control_systems_accept_only_their_robot_types(robot_class, control, ok):
    text = HEAD + f"robot {robot_class} {control} 0 0 0 x000000 xFF0000 2\n"
    k = _kernel(text)
    if ok:
        k.start_trial()
        k.step()
    else:
        with pytest.raises(TbsimError, match="class conflict"):
            k.start_trial()
