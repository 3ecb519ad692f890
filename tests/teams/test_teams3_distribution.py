"""With their own seeded streams, the three Math.random() teams score like Java's (by distribution).

By default each robot of DaveHeteroG, DoogHeteroG and DoogHomoG draws its ``Math.random()``
stand-in from its own stream of the run (:func:`tbsim.randomness.math_random`), so tbsim's
games are reproducible but cannot equal any particular Java run. They are compared with 30
unseeded Java runs per pairing (dsc seeds 1-30, tests/teams/data/java_games_teams3.json):
goals per side after the first 120 s of each game (a 120 s game is exactly the first 120 s of a
full one), tbsim seeds 1-10, two-sided Mann-Whitney U at α = 0.01 for each side. The
full-length comparison (600 s, seeds 1-30) is ``python3 bench/bench_randomness.py --soccer``.
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from gamekit import stock_scene
from tbsim.kernel import Kernel
from tbsim.rank_tests import mann_whitney

DATA = json.loads((Path(__file__).parent / "data" / "java_games_teams3.json").read_text())
HORIZON_MS = 120000
SEEDS = range(1, 11)
ALPHA = 0.01
PAIRINGS = sorted({(g["west"], g["east"]) for g in DATA["unseeded"]})


def score_at(goals: list, horizon_ms: int) -> tuple[int, int]:
    """West and East goals scored up to ``horizon_ms`` from a goal timeline."""
    w = e = 0
    for t, gw, ge in goals:
        if t <= horizon_ms:
            w, e = gw, ge
    return w, e


def tbsim_score(west: str, east: str, seed: int) -> tuple[int, int]:
    kernel = Kernel(stock_scene(west, east), math="exact", seed=seed, timeout=HORIZON_MS)
    kernel.run()
    report = kernel.world.ball.report()
    return report["west"], report["east"]


@pytest.mark.slow
@pytest.mark.parametrize("pairing", PAIRINGS, ids=[f"{w}-vs-{e}" for w, e in PAIRINGS])
def test_goals_per_side_match_javas_distribution(pairing):
    west, east = pairing
    java = [score_at(g["goals"], HORIZON_MS) for g in DATA["unseeded"] if (g["west"], g["east"]) == pairing]
    assert len(java) == 30
    ours = [tbsim_score(west, east, s) for s in SEEDS]
    for side in (0, 1):
        result = mann_whitney([j[side] for j in java], [o[side] for o in ours])
        assert result.p >= ALPHA, (side, result, java, ours)


def test_score_at_reads_a_timeline():
    goals = [[1000, 1, 0], [120000, 1, 1], [120050, 2, 1]]
    assert score_at(goals, HORIZON_MS) == (1, 1)
    assert score_at([], HORIZON_MS) == (0, 0)
