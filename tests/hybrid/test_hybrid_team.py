"""The hybrid team plays full games on both sides, deterministically, with its roles decided
once per step for the whole side through the run context."""

from __future__ import annotations

import pytest

from tbsim.controllers.hybrid.board import TeamBoard
from tbsim.controllers.hybrid.settings import PACKAGED_WEIGHTS, read_hybrid_settings, side_options
from tbsim.errors import TbsimError

from hybridkit import board, game, kernel


@pytest.mark.parametrize("skills", ["learned", "scripted"])
@pytest.mark.parametrize("west,east", [("HybridTeam", "BasicTeam"), ("Kechze", "HybridTeam")])
def test_plays_on_both_sides(west: str, east: str, skills: str) -> None:
    result, _ = game(west=west, east=east, seconds=8, hybrid_skills=skills)
    trial = result.trials[0]
    assert trial.steps == 161
    assert isinstance(trial.report["west"], int) and isinstance(trial.report["east"], int)


def test_same_seed_same_game_and_seeds_differ() -> None:
    def trace(seed: int) -> list[tuple[float, float]]:
        k = kernel(seed=seed, seconds=6)
        out: list[tuple[float, float]] = []
        k.start_trial()
        k.run_trial(on_step=lambda kk: out.append((kk.world.ball.x, kk.world.ball.y)))
        return out

    a = trace(4)
    assert a == trace(4)
    assert a != trace(5)


def test_two_interleaved_runs_do_not_share_state() -> None:
    def where(kk):  # type: ignore[no-untyped-def]
        return [(r.x, r.y) for r in kk.world.robots] + [(kk.world.ball.x, kk.world.ball.y)]

    alone = []
    k = kernel(seed=2, seconds=4)
    k.start_trial()
    k.run_trial(on_step=lambda kk: alone.append(where(kk)))
    k1, k2 = kernel(seed=2, seconds=4), kernel(west="HybridTeam", east="HybridTeam", seed=9,
                                                seconds=4)
    both = []
    done = False
    while not done:
        done = k1.step()
        both.append(where(k1))
        k2.step()
    assert both == alone


def test_one_decision_per_step_per_side(monkeypatch) -> None:  # type: ignore[no-untyped-def]
    calls: list[tuple[int, int]] = []
    real = TeamBoard._decide

    def spy(self, t, fresh, team_size):  # type: ignore[no-untyped-def]
        calls.append((id(self), t))
        real(self, t, fresh, team_size)

    monkeypatch.setattr(TeamBoard, "_decide", spy)
    _, k = game(west="HybridTeam", east="HybridTeam", seconds=3)
    assert len(calls) == len(set(calls)) == 2 * 61  # two sides, 61 steps, one decision each
    for side in ("west", "east"):
        roles = [r for r, _ in board(k, side).roles.values()]
        assert roles.count("goalie") == 1 and len(roles) == 5
        assert sum(r in ("interceptor", "shooter", "dribbler") for r in roles) == 1


def test_scripted_skills_load_no_weights() -> None:
    _, k = game(seconds=1, hybrid_skills="scripted")
    assert not [n for n in k.context.learners if n.startswith("hybrid:")]
    _, k = game(seconds=1)
    names = sorted(n.split(":")[1] for n in k.context.learners if n.startswith("hybrid:"))
    assert names == ["interception", "shooting"]


def test_side_options_override() -> None:
    opts = {"hybrid_skills": "learned", "hybrid_east_skills": "scripted", "other": "1"}
    assert side_options(opts, east=True) == {"hybrid_skills": "scripted"}
    assert read_hybrid_settings(opts, east=False).skills == "learned"
    s = read_hybrid_settings({}, east=False)
    assert s.shooter_weights == PACKAGED_WEIGHTS["shooter"] and s.role_policy == "rules"


def test_bad_option_names_the_key() -> None:
    with pytest.raises(TbsimError, match="hybrid_skills"):
        read_hybrid_settings({"hybrid_skills": "clever"}, east=False)
    with pytest.raises(TbsimError, match="hybrid_defenders"):
        read_hybrid_settings({"hybrid_west_defenders": "7"}, east=False)


def test_missing_weights_file_is_a_clean_error(tmp_path) -> None:  # type: ignore[no-untyped-def]
    with pytest.raises(TbsimError, match="shooting weights"):
        game(seconds=1, hybrid_shooter_weights=str(tmp_path / "none.npz"))
