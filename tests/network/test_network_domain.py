"""NetNodeSim's inertness, the registrations and the CLI on ``Domains/Network/demo.dsc``."""

from __future__ import annotations

import json
from pathlib import Path

from tbsim.cli import main
from tbsim.controllers.network.dumbnode import DumbNode, DumbNodeGen
from tbsim.network.robot import NetNodeSim
from tbsim.plugins import build_registry

DATA = Path(__file__).parent / "data"


def _class(factory):
    """The class a registered factory makes (built-ins register lazy factories)."""
    return factory.resolve() if hasattr(factory, "resolve") else factory


def test_java_names_and_bare_aliases_are_registered():
    reg = build_registry()
    assert _class(reg.lookup("robot", "EDU.cmu.cs.coral.abstractrobot.NetNodeSim")) is NetNodeSim
    assert _class(reg.lookup("robot", "NetNodeSim")) is NetNodeSim
    assert _class(reg.lookup("control", "DumbNodeGen")) is DumbNodeGen
    assert _class(reg.lookup("control", "Network.DumbNode")) is DumbNode
    assert _class(reg.lookup("control", "ControlSystemNetNode")) is not None


def test_a_node_is_a_motionless_non_obstacle_that_senses_nothing():
    node = NetNodeSim()
    node.init(3.0, 4.0, 1.0, 9.0, 0, 0xFF0000, 2, 0, 0)
    node.set_steer_heading(0, 2.0)
    node.set_speed(0, 1.0)
    node.step(100, None)
    assert (node.x, node.y, node.get_steer_heading(), node.get_time()) == (3.0, 4.0, 0.0, 100)
    assert not node.is_obstacle and not node.is_pushable and not node.is_pickupable
    assert node.get_obstacles(-1) == node.get_visual_objects(-1, 2) == node.get_teammates(-1) == []
    assert node.closest_dist(3.0, 5.5) == 1.0  # a 0.5 m disc whatever the .dsc radius


def test_tbsim_run_with_a_5000_ms_timeout(capsys):
    assert main(["run", str(DATA / "demo.dsc"), "--timeout", "5000", "--json"]) == 0
    trial = json.loads(capsys.readouterr().out)["trials"][0]
    assert (trial["steps"], trial["sim_time_ms"]) == (51, 5000)
    assert [n["player"] for n in trial["network"]["nodes"]] == [0, 1, 2]
    assert trial["network"]["sent"] == trial["network"]["received"] > 0
