"""The Python API (RunSpec → run_games) and the pieces under it: seeds, teams, CSV, statistics."""

from __future__ import annotations

import io
import sys
from pathlib import Path

import pytest

from tbsim import dsc
from tbsim.batch import RunSpec, parse_seeds, run_games, with_teams
from tbsim.batch.progress import Progress
from tbsim.batch.results_csv import ResultsFile
from tbsim.batch.specs import GameResult, team_names
from tbsim.batch.stats import mean_ci, standings, summarise, t_quantile
from tbsim.errors import TbsimError

sys.path.insert(0, str(Path(__file__).parent))
from teamkit import ROBOCUP, team_dir  # noqa: E402


def test_parse_seeds():
    assert parse_seeds("1-5") == [1, 2, 3, 4, 5]
    assert parse_seeds("7") == [7]
    assert parse_seeds("3, 1-2,3,10-11") == [3, 1, 2, 10, 11]
    assert parse_seeds("-2--1") == [-2, -1]
    for bad in ("", "a", "1-", "5-1", "1-2-3"):
        with pytest.raises(TbsimError):
            parse_seeds(bad)


def test_with_teams_replaces_one_side_and_keeps_positions():
    scene = dsc.load(ROBOCUP)
    assert team_names(scene) == ("AIKHomoG", "SchemaDemo")
    new = with_teams(scene, west="GoToBall")
    assert team_names(new) == ("GoToBall", "SchemaDemo")
    for old, e in zip(scene.entities, new.entities):
        assert (getattr(e, "x", None), getattr(e, "pos", None)) == (getattr(old, "x", None), old.pos)
        if hasattr(e, "control_pos"):
            assert e.control_pos == old.control_pos
    assert scene.robots[0].control_class == "AIKHomoG"  # the original is untouched
    assert with_teams(scene) is scene


def test_run_games_from_specs_in_any_order_of_completion(tmp_path):
    specs = [RunSpec(ROBOCUP, seed=s, west=w, east="BasicTeam", timeout=3000, paths=(team_dir(tmp_path),))
             for s, w in [(1, "GoToBall"), (2, "CrashTeam"), (3, "CrashTeam"), (4, "SchemaDemo")]]
    results = sorted(run_games(specs, jobs=2), key=lambda r: r.index)
    assert [r.index for r in results] == [0, 1, 2, 3]
    assert [r.west_team for r in results] == ["GoToBall", "CrashTeam", "CrashTeam", "SchemaDemo"]
    # CrashTeam raises when its robot's control seed is even: so with seed 3, not with seed 2
    assert [r.status for r in results] == ["ok", "ok", "failed", "ok"]
    # a 3000 ms timeout at 50 ms steps: 3000/50 + 1 steps (spec §3.4), the last at 3000 ms
    assert [(r.steps, r.sim_time_ms) for r in results] == [(61, 3000), (61, 3000), (None, None), (61, 3000)]
    assert results[2].error.endswith(":148:50: control system CrashTeam of robot 6 raised RuntimeError in step() "
                                     "at step 0 (t = 0 ms): boom [CrashTeam.py:9]")
    inline = sorted(run_games(specs, backend="inline"), key=lambda r: r.index)

    def outcome(r: GameResult) -> tuple:
        return (r.status, r.west_score, r.east_score, r.steps, r.sim_time_ms, r.goals)

    assert [outcome(r) for r in inline] == [outcome(r) for r in results]


def test_run_games_checks_before_playing():
    with pytest.raises(TbsimError, match="NoSuch"):
        run_games([RunSpec(ROBOCUP, east="NoSuch")])
    with pytest.raises(TbsimError, match="math"):
        run_games([RunSpec(ROBOCUP, math="sloppy")])
    with pytest.raises(TbsimError, match="needs a .dsc file"):
        RunSpec()


def _result(i, seed, w, e, status="ok"):
    return GameResult(i, "f.dsc", seed, "A", "B", "", "exact", 1000, status, w, e, 21, 1000, 0.5,
                      ((100, 1, 0),) if w else (), "" if status == "ok" else "boom, \"quoted\"")


def test_results_file_round_trip_and_torn_tail(tmp_path):
    path = tmp_path / "r.csv"
    f = ResultsFile(path).open()
    f.append(_result(0, 1, 1, 0))
    f.append(_result(1, 2, None, None, "failed"))
    f.close()
    text = path.read_text()
    path.write_text(text + '2,f.dsc,3,A,B,0,0,21,1000,0.5,ok,,,exa')  # killed mid-write
    again = ResultsFile(path).open()
    assert again.torn and len(again.finished) == 2
    assert path.read_text() == text  # the torn tail is gone before anything is appended
    assert again.finished[_result(1, 2, None, None).key].error == 'boom, "quoted"'
    assert again.is_finished("f.dsc", 1, "A", "B", "", "exact", 1000)
    again.drop([_result(1, 2, None, None).key])
    again.close()
    assert len(path.read_text().splitlines()) == 2


def test_t_quantile_and_intervals():
    assert t_quantile(0.975, 1) == pytest.approx(12.7062, abs=1e-4)
    assert t_quantile(0.975, 9) == pytest.approx(2.2622, abs=1e-3)
    assert t_quantile(0.975, 29) == pytest.approx(2.0452, abs=1e-3)
    ci = mean_ci([1, 2, 3, 4])
    assert ci.mean == 2.5 and ci.half_width == pytest.approx(3.1824 * (1.6667 / 4) ** 0.5, rel=2e-3)
    assert mean_ci([5]).half_width is None


def test_summary_and_standings_count_wins_draws_losses():
    rs = [_result(0, 1, 2, 0), _result(1, 2, 1, 1), _result(2, 3, 0, 3), _result(3, 4, None, None, "failed")]
    s = summarise(rs)
    assert (s.games, s.ok, s.failed, s.west_wins, s.draws, s.east_wins) == (4, 3, 1, 1, 1, 1)
    assert s.west.mean == 1.0 and s.east.mean == pytest.approx(4 / 3)
    table = {t.team: t for t in standings(rs, ["A", "B"])}
    assert (table["A"].wins, table["A"].draws, table["A"].losses, table["A"].points) == (1, 1, 1, 4)
    assert table["B"].goals_for == 4 and table["B"].failed == 1


def test_progress_bar_eta_only_on_request():
    buf = io.StringIO()
    bar = Progress(4, 1, stream=buf, enabled=True)
    bar.show()
    assert "1/4 games" in buf.getvalue() and "ETA --:--" in buf.getvalue()
    bar.advance()
    assert "2/4 games" in buf.getvalue() and "ETA 0:" in buf.getvalue()
    bar.close()
    quiet = io.StringIO()
    Progress(4, stream=quiet).advance()  # StringIO is not a terminal
    assert quiet.getvalue() == ""
