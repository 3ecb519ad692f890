"""``tbsim tournament`` resumes like ``tbsim batch``: run again on a results file cut mid-row (as a
kill leaves it), it keeps the finished games, drops the torn row, plays only what is missing, and
ends with the games and the standings of an uninterrupted tournament."""

from __future__ import annotations

import csv
from pathlib import Path

from tbsim.cli import main

REPO = Path(__file__).resolve().parents[2]
ROBOCUP = str(REPO / "descriptions" / "robocup.dsc")
ARGS = ["--teams", "BasicTeam,GoToBall", "--seeds", "1-2", "--timeout", "30000", "--jobs", "2"]


def _games(path: Path) -> list[dict[str, str]]:
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def _outcomes(path: Path) -> list[tuple[str, ...]]:
    return sorted(tuple(v for k, v in g.items() if k != "wall_s") for g in _games(path))


def test_tournament_resumes_after_a_torn_write(tmp_path, capsys):
    full = tmp_path / "full.csv"
    assert main(["tournament", ROBOCUP, *ARGS, "--out", str(full)]) == 0
    lines = full.read_text().splitlines(keepends=True)
    assert len(lines) == 1 + 2 * 2  # header, 2 ordered pairings × 2 seeds
    cut = tmp_path / "cut.csv"
    cut.write_text(lines[0] + lines[1] + lines[2][: len(lines[2]) // 2])  # one game done, one torn
    capsys.readouterr()
    assert main(["tournament", ROBOCUP, *ARGS, "--out", str(cut)]) == 0
    assert "1 games were already there" in capsys.readouterr().err
    assert _outcomes(cut) == _outcomes(full)
    assert _games(cut)[0] == _games(full)[0]  # kept as written, wall time included: not replayed
    assert (tmp_path / "cut-table.csv").read_text() == (tmp_path / "full-table.csv").read_text()
    before = cut.read_text()
    assert main(["tournament", ROBOCUP, *ARGS, "--out", str(cut)]) == 0  # complete: nothing replayed
    assert cut.read_text() == before
