"""Issue 15 (part 4): CDTeamHetero, FemmeBotsHeteroG, PermHomoG, SchemaNewHetero and SibHeteroG
replay TeamBots' own games in exact math.

The reference is ``data/java_games_teams4.json`` (how it was made: ``data/java_games_teams4.md``):
for each team T, T vs SchemaDemo and BasicTeam vs T on robocup.dsc, seeds 1-5, and T vs T at
seed 1: each side's goal times (ms), the steps run and how many ``score:`` lines the Clay teams
printed; plus every robot's commanded heading and speed at steps 0 and 1 (seed 3). None of the
five teams draws random numbers or keeps static state, so Java's games are deterministic and exact
mode must reproduce every goal at the same millisecond. What Java printed must arrive as log
records, with nothing on stdout.

A whole game costs 1-4 s; the fifty-five run by default.
"""

from __future__ import annotations

import json
import logging
from pathlib import Path

import pytest

from gamekit import commands, new_game, play, step

DATA = json.loads((Path(__file__).parent / "data" / "java_games_teams4.json").read_text())
TEAMS = ("CDTeamHetero", "FemmeBotsHeteroG", "PermHomoG", "SchemaNewHetero", "SibHeteroG")


def goal_times(report: dict) -> tuple[list[int], list[int]]:
    """Each side's goal times from the ball's report ([time, west, east] after every goal)."""
    west: list[int] = []
    east: list[int] = []
    before = (0, 0)
    for time_ms, w, e in report["goals"]:
        if w > before[0]:
            west.append(time_ms)
        if e > before[1]:
            east.append(time_ms)
        before = (w, e)
    return west, east


def test_reference_covers_every_team_on_both_sides():
    keys = {(g["west"], g["east"], g["seed"]) for g in DATA["games"]}
    for team in TEAMS:
        for seed in range(1, 6):
            assert (team, "SchemaDemo", seed) in keys
            assert ("BasicTeam", team, seed) in keys
        assert (team, team, 1) in keys


@pytest.mark.slow
@pytest.mark.parametrize(
    "ref", DATA["games"], ids=lambda g: f"{g['west']}-vs-{g['east']}-seed{g['seed']}"
)
def test_game_goal_timeline_matches_java(ref, caplog, capsys):
    caplog.set_level(logging.INFO, logger="tbsim.controllers.soccer")
    game = play(ref["west"], ref["east"], seed=ref["seed"], math="exact")
    report = game.ball.report()
    assert game.kernel.steps == ref["steps"]
    assert goal_times(report) == (ref["west_goals_ms"], ref["east_goals_ms"])
    assert [report["west"], report["east"]] == ref["score"]
    printed = [r for r in caplog.records if r.getMessage().startswith("score: ")]
    assert len(printed) == ref["score_lines"]
    assert capsys.readouterr().out == ""


@pytest.mark.parametrize("pairing", sorted(DATA["commands_seed3"]))
def test_steps_0_and_1_commands_match_java(pairing):
    west, east = pairing.split()
    expected = DATA["commands_seed3"][pairing]
    game = new_game(west, east, seed=3, math="exact")
    for k in (0, 1):
        step(game)
        got = {str(rid): (repr(h), repr(s)) for rid, (h, s, _) in commands(game).items()}
        want = {rid: (repr(v[k][0]), repr(v[k][1])) for rid, v in expected.items()}
        assert got == want, f"step {k}"
