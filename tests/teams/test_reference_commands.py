"""stock-teams §10.1 through the real loader, kernel and physics: Java's commands at steps 0 and 1.

Step 0 checks the team logic, the start spots and the load-time zero step; step 1 also one
physics step. Exact (fdlibm) math; values compared by repr, so the sign of zero counts too.
"""

from __future__ import annotations

import pytest

from gamekit import commands, count_kicks, new_game, step
from reference_values import STEP_COMMANDS


@pytest.mark.parametrize("pairing", sorted(STEP_COMMANDS), ids="-vs-".join)
def test_steps_0_and_1_match_java(pairing):
    game = new_game(*pairing, seed=3, math="exact")
    count_kicks(game)
    for k in (0, 1):
        game.kicks.clear()
        step(game)
        got = {rid: (repr(h), repr(s), n) for rid, (h, s, n) in commands(game).items()}
        expected = {
            rid: (repr(values[k][0]), repr(values[k][1]), values[k][2])
            for rid, values in STEP_COMMANDS[pairing].items()
        }
        assert got == expected, f"step {k}"
