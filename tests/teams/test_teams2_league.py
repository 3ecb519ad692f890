"""``tbsim tournament FILE --teams all``: every stock SoccerBots team (STOCK_TEAMS, in order) meets
every other on both sides; each of them plays a (short) game on both sides without error. A
league of twenty teams is 380 games: about 25 ms of CPU each at this timeout."""

from __future__ import annotations

import csv

from gamekit import ROBOCUP_DSC
from tbsim.cli import main
from tbsim.commands.tournament import pairings, parse_teams
from tbsim.controllers.soccer.stock import STOCK_TEAMS

MINE = ["CommTeam", "DTeam", "MattiHetero", "LoneForwardTeamHomoG"]


def test_all_is_every_stock_team_in_registry_order() -> None:
    assert parse_teams("all") == list(STOCK_TEAMS)
    assert parse_teams(" all ") == list(STOCK_TEAMS)
    assert set(MINE) <= set(parse_teams("all"))


def test_league_of_all_teams_plays_every_pairing(tmp_path, capsys) -> None:  # type: ignore[no-untyped-def]
    out = tmp_path / "league.csv"
    assert main(["tournament", str(ROBOCUP_DSC), "--teams", "all", "--seeds", "1", "--timeout", "500",
                 "--jobs", "2", "--out", str(out)]) == 0
    with open(out, newline="") as f:
        games = list(csv.DictReader(f))
    teams = list(STOCK_TEAMS)
    assert sorted((g["west_team"], g["east_team"]) for g in games) == sorted(pairings(teams))
    assert all(g["status"] == "ok" for g in games), [g for g in games if g["status"] != "ok"]
    with open(tmp_path / "league-table.csv", newline="") as f:
        table = list(csv.DictReader(f))
    assert sorted(r["team"] for r in table) == sorted(teams)
    assert all(int(r["played"]) == 2 * (len(teams) - 1) for r in table)
    assert "Traceback" not in capsys.readouterr().err
