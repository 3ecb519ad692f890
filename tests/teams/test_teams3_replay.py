"""DaveHeteroG, DoogHeteroG and DoogHomoG replay Java's games exactly, given Java's random numbers.

The three teams call unseeded ``Math.random()``, so TeamBots' own games differ from run to run
(tests/teams/data/README.md). To check the ports bit for bit anyway, the Java reference runs
seeded the JVM's single ``Math.random()`` generator with ``java.util.Random.setSeed(S)`` right
after loading the scene; tbsim's :func:`tbsim.randomness.use_one_stream` gives every consumer
that one stream, in the same call order. Exact math then has to reproduce every goal time.

Games: for each team T, T vs SchemaDemo and BasicTeam vs T, seeds 1-5 (S = seed), plus six games
of the three teams against each other and themselves (DaveHeteroG-DoogHeteroG,
DoogHeteroG-DoogHomoG, DoogHomoG-DaveHeteroG, then each team against itself; seeds 1-6): 36
games. By default only the seed-1 games run (T vs SchemaDemo and BasicTeam vs T for each T, and
DaveHeteroG vs DoogHeteroG: seven); TBSIM_ALL_TEAMS3_GAMES=1 runs all 36.
"""

from __future__ import annotations

import json
import os
from pathlib import Path

import pytest

from gamekit import stock_scene
from tbsim.kernel import Kernel
from tbsim.randomness import use_one_stream

DATA = json.loads((Path(__file__).parent / "data" / "java_games_teams3.json").read_text())
GAMES = DATA["seeded"]
ALL = os.environ.get("TBSIM_ALL_TEAMS3_GAMES", "") not in ("", "0")


def _id(g: dict) -> str:
    return f"{g['west']}-vs-{g['east']}-seed{g['seed']}"


def _params():
    for g in GAMES:
        marks = [pytest.mark.slow]
        if g["seed"] != 1 and not ALL:
            marks.append(pytest.mark.skip(reason="opted out: seeds 2-6 run with TBSIM_ALL_TEAMS3_GAMES=1"))
        yield pytest.param(g, id=_id(g), marks=marks)


@pytest.mark.parametrize("game", list(_params()))
def test_game_with_javas_random_numbers_matches_java(game):
    kernel = Kernel(stock_scene(game["west"], game["east"]), math="exact", seed=game["seed"])
    use_one_stream(kernel.context, game["math_seed"])
    kernel.start_trial()
    kernel.run_trial()
    assert kernel.steps == game["steps"]
    report = kernel.world.ball.report()
    assert [list(g) for g in report["goals"]] == game["goals"]
    assert [report["west"], report["east"]] == game["score"]
