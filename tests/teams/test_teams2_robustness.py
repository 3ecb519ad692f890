"""The four teams2 teams outside the stock game: tbsim's controller check (both sides and self-play,
fast math, reproducible), and other team sizes (player numbers are id % team size, so small teams
lack some roles; CommTeam's sender, player 3, exists only with 4 or more a side, and then slot 2
is always a teammate).
"""

from __future__ import annotations

import pytest

from tbsim import dsc
from tbsim.controllers.soccer.stock import STOCK_TEAMS
from tbsim.kernel import Kernel
from tbsim.testing import check_controller, soccer_scene_text

MINE = ["CommTeam", "DTeam", "MattiHetero", "LoneForwardTeamHomoG"]


@pytest.mark.parametrize("name", MINE)
def test_controller_check_passes(name: str) -> None:
    out = check_controller(STOCK_TEAMS[name], timeout=5000)
    assert set(out) == {"west", "east", "self"}


@pytest.mark.parametrize("name", MINE)
@pytest.mark.parametrize("per_side", [1, 2, 4, 7])
def test_other_team_sizes_play(name: str, per_side: int) -> None:
    text = soccer_scene_text(name, name, per_side=per_side, timeout=5000)
    result = Kernel(dsc.parse_text(text, "<sizes>"), math="fast").run()
    assert result.trials[0].steps == 101

