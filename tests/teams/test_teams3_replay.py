"""DaveHeteroG, DoogHeteroG and DoogHomoG replay Java's games exactly, given Java's random numbers.

The three teams call unseeded ``Math.random()``, so TeamBots' own games differ from run to run
(tests/teams/data/README.md). To check the ports bit for bit anyway, the Java reference runs
seeded the JVM's single ``Math.random()`` generator with ``java.util.Random.setSeed(S)`` right
after loading the scene; tbsim's :func:`tbsim.randomness.use_one_stream` gives every consumer
that one stream, in the same call order. Exact math then has to reproduce every goal time.

Games: for each team T, T vs SchemaDemo and BasicTeam vs T, seeds 1-5 (S = seed), plus six games
of the three teams against each other and themselves (both sides, all three as West and East).
About 2-3 s each in exact mode.
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from gamekit import stock_scene
from tbsim.kernel import Kernel
from tbsim.randomness import use_one_stream

DATA = json.loads((Path(__file__).parent / "data" / "java_games_teams3.json").read_text())
GAMES = DATA["seeded"]


def _id(g: dict) -> str:
    return f"{g['west']}-vs-{g['east']}-seed{g['seed']}"


@pytest.mark.slow
@pytest.mark.parametrize("game", GAMES, ids=[_id(g) for g in GAMES])
def test_game_with_javas_random_numbers_matches_java(game):
    kernel = Kernel(stock_scene(game["west"], game["east"]), math="exact", seed=game["seed"])
    use_one_stream(kernel.context, game["math_seed"])
    kernel.start_trial()
    kernel.run_trial()
    assert kernel.steps == game["steps"]
    report = kernel.world.ball.report()
    assert [list(g) for g in report["goals"]] == game["goals"]
    assert [report["west"], report["east"]] == game["score"]
