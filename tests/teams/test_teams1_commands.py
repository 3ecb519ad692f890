"""Steps 0–2: every robot's commanded heading and speed equal Java's, bit for bit (exact math).

Reference: ``data/java_commands_teams1.json`` (stock robocup.dsc, seed 3; BrianTeam, BriSpec and
JunTeamHeteroG against SchemaDemo and BasicTeam). Step 0 is the one where the kin sensors are
still empty (a TeamBots quirk every team sees); ``repr`` keeps the sign of zero.
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from gamekit import new_game

DATA = json.loads((Path(__file__).parent / "data" / "java_commands_teams1.json").read_text())
COMMANDS = DATA["commands"]


@pytest.mark.parametrize("pairing", sorted(COMMANDS), ids=lambda p: p.replace(" ", "-vs-"))
def test_first_three_steps_command_what_java_commands(pairing):
    west, east = pairing.split()
    game = new_game(west, east, seed=3, math="exact")
    for step in range(3):
        game.kernel.step()
        got = {str(r.id): (repr(r.desired_heading), repr(r.desired_speed)) for r in game.robots}
        expected = {rid: (repr(h), repr(s)) for rid, (h, s) in COMMANDS[pairing][str(step)].items()}
        assert got == expected, f"step {step}"
