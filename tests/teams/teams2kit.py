"""Shared helpers for the teams2 tests: the Java reference games and a log recorder.

``data/java_games_teams2.json`` holds TeamBots 2.0e's own games of CommTeam, DTeam, MattiHetero and
LoneForwardTeamHomoG (see data/README-teams2.md for how they were made).
"""

from __future__ import annotations

import json
import logging
from pathlib import Path

_DATA = Path(__file__).resolve().parent / "data" / "java_games_teams2.json"
JAVA_GAMES = json.loads(_DATA.read_text(encoding="utf-8"))["games"]

COMMTEAM_LOG = "tbsim.controllers.soccer.commteam"
MATTI_LOG = "tbsim.controllers.soccer.mattihetero"


class Recorder(logging.Handler):
    """Collects (sim_time_ms, message) of every record a team logs."""

    def __init__(self) -> None:
        super().__init__(logging.INFO)
        self.records: list[tuple[int, str]] = []

    def emit(self, record: logging.LogRecord) -> None:
        self.records.append((getattr(record, "sim_time_ms", -1), record.getMessage()))


class recording:
    """``with recording(name) as rec:`` attaches a Recorder to logger ``name`` at INFO."""

    def __init__(self, name: str) -> None:
        self.logger = logging.getLogger(name)
        self.recorder = Recorder()

    def __enter__(self) -> Recorder:
        self._level = self.logger.level
        self.logger.setLevel(logging.INFO)
        self.logger.addHandler(self.recorder)
        return self.recorder

    def __exit__(self, *exc: object) -> None:
        self.logger.removeHandler(self.recorder)
        self.logger.setLevel(self._level)


def goal_timeline(report: dict) -> tuple[list[int], list[int]]:
    """(West goal times, East goal times) in ms, from the ball's report."""
    west: list[int] = []
    east: list[int] = []
    w = e = 0
    for t, nw, ne in report["goals"]:
        if nw > w:
            west.append(t)
        if ne > e:
            east.append(t)
        w, e = nw, ne
    return west, east
