"""``tbsim experiment team`` (league table) and ``tbsim experiment cooperative`` (learning curve):
deterministic whatever the number of workers, resumable, documented output."""

from __future__ import annotations

import csv

import pytest

from tbsim.cli import main
from tbsim.experiments.team import league_rows, run_team_league, stock_team_names


def _games(path) -> list[dict[str, str]]:  # type: ignore[no-untyped-def]
    with open(path, newline="") as f:
        return [{k: v for k, v in r.items() if k != "wall_s"} for r in csv.DictReader(f)]


def test_league_same_games_any_jobs_and_resumes(tmp_path) -> None:  # type: ignore[no-untyped-def]
    a, b = tmp_path / "a", tmp_path / "b"
    args = ["--seeds", "2", "--game-time", "4", "--opponents", "GoToBall", "--quiet"]
    assert main(["experiment", "team", *args, "--jobs", "1", "--out", str(a)]) == 0
    assert main(["experiment", "team", *args, "--jobs", "2", "--out", str(b)]) == 0
    rows = _games(a / "games.csv")
    assert rows == _games(b / "games.csv")
    assert len(rows) == 2 * 2 * 2  # variants x sides x seeds
    assert {(r["variant"], r["side"]) for r in rows} == {(v, s) for v in ("learned", "scripted")
                                                         for s in ("west", "east")}
    res = run_team_league(str(a), seeds=2, opponents=["GoToBall"], game_time=4, jobs=1)
    assert res["new_games"] == 0 and res["games"] == 8
    report = (a / "REPORT.md").read_text()
    assert "| GoToBall |" in report and "paired" in report
    assert (a / "league.csv").read_text().startswith("opponent,learned_n,learned_mean,")


def test_league_plays_every_registered_stock_team_by_default(tmp_path, monkeypatch) -> None:  # type: ignore[no-untyped-def]
    seen = []
    import tbsim.experiments.team as team

    monkeypatch.setattr(team, "_play", lambda todo, *a, **k: seen.extend(todo))
    run_team_league(str(tmp_path), seeds=1, game_time=1, jobs=1)
    assert sorted({ident["opponent"] for ident, _ in seen}) == sorted(stock_team_names())
    assert len(seen) == 4 * len(stock_team_names())


def test_league_statistics() -> None:
    rows = [{"opponent": "X", "variant": v, "side": s, "seed": n, "goal_difference": gd}
            for v, base in (("learned", 1), ("scripted", 0)) for s in ("west", "east")
            for n, gd in ((1, base + 1), (2, base - 1), (3, base))]
    (e,) = league_rows(rows, ["X"])
    assert e["learned"]["n"] == 6 and e["learned"]["mean"] == pytest.approx(1.0)
    assert e["scripted"]["mean"] == pytest.approx(0.0)
    d = e["paired_diff"]
    assert d["mean"] == pytest.approx(1.0) and d["lo"] == d["hi"] == pytest.approx(1.0)


def test_unknown_opponent_is_exit_2(tmp_path, capsys) -> None:  # type: ignore[no-untyped-def]
    assert main(["experiment", "team", "--opponents", "Nobody", "--out", str(tmp_path)]) == 2
    assert "Nobody" in capsys.readouterr().err


def test_cooperative_curve_is_deterministic_and_resumes(tmp_path) -> None:  # type: ignore[no-untyped-def]
    a, b = tmp_path / "a", tmp_path / "b"
    args = ["--game-time", "3", "--eval-every", "2", "--quiet"]
    assert main(["experiment", "cooperative", "--games", "2", *args, "--out", str(a)]) == 0
    assert main(["experiment", "cooperative", "--games", "3", *args, "--out", str(a)]) == 0
    assert main(["experiment", "cooperative", "--games", "3", *args, "--out", str(b)]) == 0
    curve = (a / "curve.csv").read_text()
    assert curve == (b / "curve.csv").read_text()
    assert (a / "learners" / "g0002.npz").read_bytes() == (b / "learners" / "g0002.npz").read_bytes()
    rows = list(csv.DictReader(curve.splitlines()))
    assert [r["kind"] for r in rows] == ["train", "train", "eval", "train"]
    assert [r["opponent"] for r in rows if r["kind"] == "train"] == ["GoToBall", "BasicTeam", "GoToBall"]
    assert [r["side"] for r in rows if r["kind"] == "train"] == ["west", "west", "east"]
    assert int(rows[-1]["decisions"]) > int(rows[0]["decisions"]) > 0
    assert "advantage" in (a / "REPORT.md").read_text()
