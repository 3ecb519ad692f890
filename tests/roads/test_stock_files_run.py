"""`tbsim run FILE --timeout 5000` succeeds on the six stock files of the Book, Roads and Walls
domains (issue 16), and --json carries the Roads report."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from tbsim.cli import main

TESTS = Path(__file__).resolve().parents[1]
FILES = [
    TESTS / "book" / "data" / "Book" / "exercise2.1.dsc",
    TESTS / "book" / "data" / "Book" / "exercise2.3.dsc",
    TESTS / "book" / "data" / "Book" / "exercise2.4.dsc",
    TESTS / "roads" / "data" / "Roads" / "roads.dsc",
    TESTS / "roads" / "data" / "Roads" / "kuwait.dsc",
    TESTS / "walls" / "data" / "Walls" / "walls.dsc",
]


@pytest.mark.parametrize("path", FILES, ids=[p.name for p in FILES])
def test_run_with_a_timeout_succeeds(path, capsys):
    assert main(["run", str(path), "--timeout", "5000", "--json"]) == 0
    (trial,) = json.loads(capsys.readouterr().out)["trials"]
    assert trial["steps"] == 51 and trial["sim_time_ms"] == 5000
    if path.parent.name == "Roads":
        vans = trial["rescue_vans"]
        assert len(vans) == 3 and all(v["distance_m"] > 0 for v in vans)
