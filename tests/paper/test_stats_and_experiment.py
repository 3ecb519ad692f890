"""The statistics behind REPORT.md, and a seconds-long run of the experiment pipeline."""

from __future__ import annotations

import csv
import json

import numpy as np
import pytest

from tbsim.experiments.stats import mean_ci, moving_average, spearman, t_cdf, t_quantile, welch
from tbsim.experiments.suite import run_paper


def test_student_t() -> None:
    assert t_cdf(2.0, 10) == pytest.approx(0.963306, abs=1e-6)
    assert t_cdf(0.0, 3) == pytest.approx(0.5)
    assert t_quantile(0.975, 5) == pytest.approx(2.570582, abs=1e-6)
    assert t_quantile(0.975, 1e7) == pytest.approx(1.959964, abs=1e-5)


def test_welch_and_ci() -> None:
    w = welch([1, 2, 3, 4, 5], [2, 4, 6, 8, 10])
    assert w.diff == -3 and w.df == pytest.approx(5.882, abs=1e-3)
    assert w.t == pytest.approx(-1.8974, abs=1e-4) and w.p == pytest.approx(0.1075, abs=1e-3)
    m, se, lo, hi = mean_ci([1.0, 2.0, 3.0])
    assert (m, se) == (2.0, pytest.approx(0.57735, abs=1e-5))
    assert lo == pytest.approx(2 - 4.302653 * 0.57735, abs=1e-4)


def test_moving_average_and_spearman() -> None:
    assert moving_average([1, 2, 3, 4], 2).tolist() == [1.0, 1.5, 2.5, 3.5]
    assert spearman([1, 2, 3, 4], [10, 20, 15, 40]) == pytest.approx(0.8)
    assert spearman([1, 2, 3], [3, 2, 1]) == pytest.approx(-1.0)


def test_experiment_pipeline_writes_tables_curves_claims_and_report(tmp_path) -> None:  # type: ignore[no-untyped-def]
    out = tmp_path / "exp"
    sets = {"alpha_mode": "per_weight"}
    res = run_paper(str(out), profile_name="smoke", jobs=1, only=["table1", "fig11"],
                    progress=False, sets=sets)
    # fig11's replacing-trace series is Table 1's γ 0.93, α 0.007 cell
    assert res["failures"] == 0 and res["runs"] == 8 * 2 + 2 * 2
    cfg = json.loads((out / "configs" / "inter_sarsa_rep_a0.007_g0.93_l0.9_e0.1_pw_near"
                      / "config.json").read_text())
    assert cfg["alpha_mode"] == "per_weight"
    rows = list(csv.DictReader(open(out / "table1.csv")))
    assert [float(r["alpha"]) for r in rows] == [0.001, 0.003, 0.005, 0.007, 0.01, 0.013, 0.015, 0.02]
    assert rows[3]["paper"] == "-20.53" and rows[3]["runs"] == "2"
    curves = list(csv.DictReader(open(out / "fig11.csv")))
    assert {r["series"] for r in curves} == {"no traces α 0.005 γ 0.93", "replacing α 0.007 γ 0.93",
                                             "accumulating α 0.007 γ 0.91"}
    claims = list(csv.DictReader(open(out / "claims.csv")))
    assert any(c["claim"] == "accumulating traces beat replacing traces" for c in claims)
    assert all(c["verdict"] in {"supported", "contradicted", "not resolved", "consistent",
                                "not supported", "not tested"} for c in claims)
    report = (out / "REPORT.md").read_text()
    assert "The paper's claims against our numbers" in report and "Table 1" in report
    again = run_paper(str(out), profile_name="smoke", jobs=1, only=["table1", "fig11"],
                      progress=False, sets=sets)
    assert again["new_episodes"] == 0  # complete runs are reused
    assert np.isfinite(float(rows[0]["mean_return"]))


def test_profile_help_states_each_profile_and_matches_the_profiles() -> None:
    from tbsim.commands.experiment import PROFILE_HELP
    from tbsim.experiments.paper import PROFILES

    assert PROFILE_HELP == {name: p.about for name, p in PROFILES.items()}
    assert all("episodes" in about and "runs" in about for about in PROFILE_HELP.values())


def test_set_selects_the_other_readings_and_rejects_unknown_keys() -> None:
    from tbsim.errors import TbsimError
    from tbsim.experiments.paper import PAPER_CHOICES, choices_from_sets

    c = choices_from_sets({"alpha_mode": "total", "geometry": "far", "goalie": "tracking",
                           "interception.launch_speed": "0.7"})
    assert (c.alpha_mode, c.geometry, c.goalie) == ("total", "far", "tracking")
    cfg = c.intercept(alpha=0.007)
    assert cfg.options()["alpha"] == "0.007" and cfg.options()["launch_speed"] == "0.7"
    assert cfg.options()["ball_x"] == "0.9" and "launch_speed-0.7" in cfg.key
    assert choices_from_sets({}) == PAPER_CHOICES
    with pytest.raises(TbsimError, match="geometry"):
        choices_from_sets({"geometry": "sideways"})
    with pytest.raises(TbsimError, match="interception.KEY"):
        choices_from_sets({"launch_speed": "0.7"})
