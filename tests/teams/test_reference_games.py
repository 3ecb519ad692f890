"""stock-teams §10.2: whole seed-3 (and seed-11) games reproduce Java's scores, in exact math.

Java's reference runs used fdlibm everywhere; tbsim's exact mode does too, so the chaotic games
must come out identical: same final score, and for the stock game the same goal times. A
mismatch means a bit differs somewhere in kernel, physics, sensors or teams.

Each game takes 3–8 s (exact math is pure Python); all nineteen run by default (about two
minutes). Set TBSIM_QUICK_REFERENCE_GAMES=1 to play only three, which between them exercise all
five teams.
"""

from __future__ import annotations

import os

import pytest

from gamekit import play
from reference_values import GAME_RESULTS, STOCK_GAME_GOALS_MS

DEFAULT_GAMES = {
    ("AIKHomoG", "SchemaDemo", 3),  # the stock robocup.dsc game
    ("BasicTeam", "GoToBall", 3),
    ("Kechze", "BasicTeam", 3),
}
ALL_GAMES = os.environ.get("TBSIM_QUICK_REFERENCE_GAMES", "") in ("", "0")


def _params() -> list:
    """A list, not a generator: pytest 10 refuses non-Collection argvalues."""
    params = []
    for key in GAME_RESULTS:
        marks = [pytest.mark.slow]
        if key not in DEFAULT_GAMES and not ALL_GAMES:
            marks.append(pytest.mark.skip(reason="opted out: TBSIM_QUICK_REFERENCE_GAMES is set"))
        params.append(pytest.param(key, id=f"{key[0]}-vs-{key[1]}-seed{key[2]}", marks=marks))
    return params


@pytest.mark.parametrize("key", _params())
def test_whole_game_score_matches_java(key):
    west, east, seed = key
    game = play(west, east, seed=seed, math="exact")
    assert game.kernel.steps == 12001
    report = game.ball.report()
    assert (report["west"], report["east"]) == GAME_RESULTS[key]
    if (west, east, seed) == ("AIKHomoG", "SchemaDemo", 3):
        assert [g[0] for g in report["goals"]] == list(STOCK_GAME_GOALS_MS)
        assert [g[1:] for g in report["goals"]] == [[1, 0], [2, 0]]
