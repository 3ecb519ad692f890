"""CommTeam, DTeam, MattiHetero and LoneForwardTeamHomoG replay TeamBots' own games exactly.

For each team T: T vs SchemaDemo and BasicTeam vs T, seeds 1–5, and T vs T (seed 1 by default;
all five with TBSIM_ALL_TEAMS2_GAMES=1), in exact math, through the stock robocup.dsc layout. Each
game must give Java's goal timeline (every West and East goal time), final score and step count.
Where the team prints, the print is checked too: CommTeam's "2 received:" lines (one per message:
how many, and when, which pins TeamBots' delivery timing) and MattiHetero's "shot: v" lines (the
time and value of every kick it takes), both of which tbsim sends to logging.

DTeam vs DTeam is the test of Java's ``static`` side: both teams use the East side (the last
robot configured), which is why that game looks as it does in Java.
"""

from __future__ import annotations

import os

import pytest

from gamekit import play
from teams2kit import COMMTEAM_LOG, JAVA_GAMES, MATTI_LOG, goal_timeline, recording

ALL = os.environ.get("TBSIM_ALL_TEAMS2_GAMES", "") not in ("", "0")


def _params():
    for key, g in JAVA_GAMES.items():
        marks = [pytest.mark.slow]
        self_play = g["west_team"] == g["east_team"]
        if self_play and g["seed"] != 1 and not ALL:
            marks.append(pytest.mark.skip(reason="self-play seeds 2-5 need TBSIM_ALL_TEAMS2_GAMES=1"))
        yield pytest.param(key, id=key, marks=marks)


@pytest.mark.parametrize("key", list(_params()))
def test_game_replays_java(key: str) -> None:
    java = JAVA_GAMES[key]
    with recording(COMMTEAM_LOG) as messages, recording(MATTI_LOG) as shots:
        game = play(java["west_team"], java["east_team"], seed=java["seed"], math="exact")
    report = game.ball.report()
    west, east = goal_timeline(report)
    assert game.kernel.steps == java["steps"]
    assert (west, east) == (java["west_goals_ms"], java["east_goals_ms"])
    assert [report["west"], report["east"]] == java["score"]
    if "received_count" in java:
        received = [t for t, text in messages.records if text.startswith("2 received:\n")]
        assert len(received) == java["received_count"]
        assert all(text == "2 received:\nsender: 0\nval: 3 can kick\n" for _, text in messages.records)
        if "received_ms" in java:
            assert received == java["received_ms"]
    if "shots" in java:
        got = [(t, float(text.removeprefix("shot: "))) for t, text in shots.records]
        assert got == [(t, float(v)) for t, v in java["shots"]]
