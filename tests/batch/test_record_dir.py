"""``batch --record-dir``: the chosen games also write an HTML replay, and recording changes no game."""

from __future__ import annotations

import base64
import csv
import gzip
import json
import re

import pytest

from tbsim.cli import main

ROBOCUP = "descriptions/robocup.dsc"


def _payload(path) -> dict:  # type: ignore[no-untyped-def]
    text = path.read_text("utf-8")
    b64 = re.search(r'<script type="application/octet-stream" id="replay-data">([^<]*)</script>', text).group(1)
    return json.loads(gzip.decompress(base64.b64decode(b64)))


def _rows(path) -> list[dict]:  # type: ignore[no-untyped-def]
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    for r in rows:
        r.pop("wall_s")
    return rows


def test_chosen_seeds_write_replays_of_the_same_games(tmp_path):
    plain, recorded, replays = tmp_path / "plain.csv", tmp_path / "rec.csv", tmp_path / "replays"
    common = [ROBOCUP, "--seeds", "1-2", "--timeout", "12000", "--jobs", "1", "--no-progress"]
    assert main(["batch", *common, "--out", str(plain)]) == 0
    assert main(["batch", *common, "--out", str(recorded), "--record-dir", str(replays),
                 "--record-seeds", "2"]) == 0
    assert _rows(plain) == _rows(recorded)
    assert sorted(p.name for p in replays.iterdir()) == ["AIKHomoG-v-SchemaDemo-seed2.html"]
    data = _payload(replays / "AIKHomoG-v-SchemaDemo-seed2.html")
    assert data["format"] == "tbsim-replay" and data["seed"] == 2
    (trial,) = data["trials"]
    row = _rows(recorded)[1]
    assert row["seed"] == "2"
    # every step is a frame: step 0 to the last step of the game
    assert len(trial["times"]) == int(row["steps"]) + 1


def test_record_seeds_needs_a_record_dir(tmp_path, capsys):
    assert main(["batch", ROBOCUP, "--seeds", "1", "--out", str(tmp_path / "r.csv"),
                 "--record-seeds", "1"]) == 2
    assert "--record-seeds needs --record-dir" in capsys.readouterr().err


@pytest.mark.parametrize("command", [["batch"], ["tournament", "--teams", "BasicTeam,GoToBall"]])
def test_both_batch_commands_take_the_options(command, capsys):
    with pytest.raises(SystemExit):
        main([*command, "--help"])
    out = capsys.readouterr().out
    assert "--record-dir DIR" in out and "--record-seeds LIST" in out
