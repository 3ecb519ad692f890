"""``tbsim tournament``: every ordered pairing on both sides, the standings and the CSVs."""

from __future__ import annotations

import csv
import sys
from pathlib import Path

from tbsim.cli import main
from tbsim.commands.tournament import default_table_path, pairings

sys.path.insert(0, str(Path(__file__).parent))
from teamkit import ROBOCUP  # noqa: E402

TEAMS = ["BasicTeam", "SchemaDemo", "GoToBall"]


def test_pairings_cover_both_sides():
    assert pairings(["A", "B", "C"]) == [("A", "B"), ("A", "C"), ("B", "A"), ("B", "C"), ("C", "A"), ("C", "B")]
    assert len(pairings(["A", "B", "C"], self_play=True)) == 9
    assert default_table_path("out/res.csv") == str(Path("out/res-table.csv"))


def test_three_team_tournament_table_shape(tmp_path, capsys):
    out = tmp_path / "t.csv"
    assert main(["tournament", ROBOCUP, "--teams", ",".join(TEAMS), "--seeds", "1-2",
                 "--timeout", "3000", "--jobs", "2", "--out", str(out)]) == 0
    with open(out, newline="") as f:
        games = list(csv.DictReader(f))
    assert len(games) == 3 * 2 * 2  # ordered pairings × seeds
    assert {(g["west_team"], g["east_team"]) for g in games} == set(pairings(TEAMS))
    with open(tmp_path / "t-table.csv", newline="") as f:
        table = list(csv.DictReader(f))
    assert [r["rank"] for r in table] == ["1", "2", "3"]
    assert sorted(r["team"] for r in table) == sorted(TEAMS)
    for r in table:
        assert int(r["played"]) == 8  # 2 opponents × 2 sides × 2 seeds
        assert int(r["wins"]) + int(r["draws"]) + int(r["losses"]) == 8
        assert int(r["points"]) == 3 * int(r["wins"]) + int(r["draws"])
    assert sum(int(r["goal_difference"]) for r in table) == 0
    text = capsys.readouterr().out
    assert "Pts" in text and "West \\ East" in text
    matrix = text.split("West \\ East")[1].split("(cells:")[0].splitlines()
    assert len(matrix) == 1 + len(TEAMS)  # header, one row per team
    assert all(line.split()[i + 1] == "." for i, line in enumerate(matrix[1:4]))  # no self-play


def test_bad_team_lists(tmp_path, capsys):
    for teams in ("BasicTeam", "BasicTeam,BasicTeam", "BasicTeam,,GoToBall", "BasicTeam,Nope"):
        assert main(["tournament", ROBOCUP, "--teams", teams, "--out", str(tmp_path / "x.csv")]) == 2
    assert "Traceback" not in capsys.readouterr().err
