"""Step-0 commands of all four §10.1 pairings, from the team logic alone (a fake, frozen world).

Step 0 depends only on the team code, the start spots and the load-time heading (stock-teams
§10.1), so the fake robot of :mod:`fakerobot` reproduces Java's values exactly, in fdlibm math.
"""

from __future__ import annotations

import pytest

from fakerobot import stock_world
from reference_values import STEP_COMMANDS
from tbsim.controllers.soccer.stock import STOCK_TEAMS


def play_step0(west: str, east: str):
    world = stock_world()
    systems = []
    for robot in world.robots:
        cs = STOCK_TEAMS[east if robot.east else west]()
        cs.robot = robot
        cs.seed = 0
        systems.append(cs)
    for cs in systems:
        cs.configure()
    for cs in systems:
        cs.step()
    # repr keeps the sign of zero apart (Java would print −0.0 as "-0.0")
    return {r.id: (repr(r.heading), repr(r.speed), r.kicks) for r in world.robots}


@pytest.mark.parametrize("pairing", sorted(STEP_COMMANDS), ids="-vs-".join)
def test_step0_commands_match_java(pairing, exact_math):
    got = play_step0(*pairing)
    expected = {
        rid: (repr(h), repr(s), k) for rid, ((h, s, k), _) in STEP_COMMANDS[pairing].items()
    }
    assert got == expected
