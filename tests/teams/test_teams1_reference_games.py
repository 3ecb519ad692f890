"""BrianTeam, BriSpec and JunTeamHeteroG replay TeamBots' own games exactly (exact math).

The reference is ``data/java_games_teams1.json`` (how it was made: ``data/README_teams1.md``):
for each team T, T vs SchemaDemo and BasicTeam vs T with seeds 1–5, and T vs itself with seed 3,
all in the stock robocup.dsc. None of the three teams draws random numbers or reads the clock, and
Java's own runs repeat exactly, so tbsim must reproduce every goal time. For BriSpec games the
goalie's "Goalie clear the ball!" messages (printed by Java, logged by tbsim) must come at the
same steps as in Java.

33 whole games of 12 001 steps (about 2–3 s each on an idle core). With
TBSIM_QUICK_REFERENCE_GAMES=1 only the seed-1 game against SchemaDemo of each team is played.
"""

from __future__ import annotations

import json
import logging
import os
from pathlib import Path

import pytest

from gamekit import new_game

DATA = json.loads((Path(__file__).parent / "data" / "java_games_teams1.json").read_text())
GAMES = DATA["games"]
ALL_GAMES = os.environ.get("TBSIM_QUICK_REFERENCE_GAMES", "") in ("", "0")
TIMESTEP_MS = 50


def _params():
    for g in GAMES:
        quick = g["seed"] == 1 and g["east"] == "SchemaDemo"
        marks = [pytest.mark.slow]
        if not quick and not ALL_GAMES:
            marks.append(pytest.mark.skip(reason="TBSIM_QUICK_REFERENCE_GAMES is set"))
        yield pytest.param(g, id=f"{g['west']}-vs-{g['east']}-seed{g['seed']}", marks=marks)


class _GoalieClears(logging.Handler):
    """Records the step at which each "Goalie clear the ball!" message is logged."""

    def __init__(self, game) -> None:  # type: ignore[no-untyped-def]
        super().__init__(logging.INFO)
        self.robot = game.robots[0]
        self.steps: list[int] = []

    def emit(self, record: logging.LogRecord) -> None:
        if record.getMessage() == "--> Goalie clear the ball!":
            self.steps.append(self.robot.get_time() // TIMESTEP_MS)


@pytest.mark.parametrize("ref", list(_params()))
def test_whole_game_goal_times_match_java(ref, capsys):
    game = new_game(ref["west"], ref["east"], seed=ref["seed"], math="exact")
    log = logging.getLogger("tbsim.controllers.soccer.brispec")
    clears = _GoalieClears(game)
    level = log.level
    log.addHandler(clears)
    log.setLevel(logging.INFO)
    try:
        game.kernel.run_trial()
    finally:
        log.removeHandler(clears)
        log.setLevel(level)
    assert game.kernel.steps == ref["steps"]
    assert game.kernel.sim_time == ref["end_ms"]
    report = game.ball.report()
    west_ms, east_ms, score = [], [], (0, 0)
    for t, w, e in report["goals"]:
        (west_ms if w > score[0] else east_ms).append(t)
        score = (w, e)
    assert (west_ms, east_ms) == (ref["west_goals_ms"], ref["east_goals_ms"])
    assert [report["west"], report["east"]] == ref["score"]
    if "goalie_clear_steps" in ref:
        assert clears.steps == ref["goalie_clear_steps"]
    assert "Goalie clear" not in capsys.readouterr().out  # team messages never reach stdout
