"""Issue 23: every stand-in for unseeded Math.random() comes from the run's mixed-seed streams.

Distribution tests against Java: 25 runs each of TeamBots' stock Forage and ForageAAAI97 files
(tests/teams/data/java_forage_runs.json, made as tests/teams/data/README.md says) against tbsim
seeds 1-20 of the same files, at 60 s and 300 s (a 60 s run is the first 60 s of a 300 s one).
For each of first pick-up time (and its spread about the pooled median), pick-ups, deliveries of
AttractorSim and of SquiggleBallSim: two-sided Mann-Whitney U; for runs with a pick-up within
2 s: Fisher's exact test; each must give p >= 0.01. The old seeding (``Random(seed + index)``)
fails several of them (first pick-up time and its spread, early grabs; see
``bench/bench_randomness.py``).
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from tbsim import dsc
from tbsim.forage.events import compare, summarise
from tbsim.kernel import Kernel
from tbsim.kernel.context import RunContext
from tbsim.randomness import math_random, use_one_stream

DATA = Path(__file__).parent / "data"
JAVA = json.loads((DATA / "java_forage_runs.json").read_text())
ALPHA = 0.01
HORIZONS = (60000, 300000)
SEEDS = range(1, 21)


@pytest.fixture(scope="module")
def tbsim_runs():
    runs = {}
    for domain in ("Forage", "ForageAAAI97"):
        scene = dsc.load(str(DATA / domain / "forage.dsc"))
        runs[domain] = [
            Kernel(scene, seed=s, timeout=max(HORIZONS), math="exact").run().trials[0].report["forage"]["events"]
            for s in SEEDS
        ]
    return runs


@pytest.mark.slow
@pytest.mark.parametrize("horizon", HORIZONS)
@pytest.mark.parametrize("domain", ["Forage", "ForageAAAI97"])
def test_forage_runs_match_javas_distributions(tbsim_runs, domain, horizon):
    java = [summarise(r["events"], horizon) for r in JAVA["runs"][domain]]
    assert len(java) == 25
    ours = [summarise(e, horizon) for e in tbsim_runs[domain]]
    failed = [(c.name, c.mean_a, c.mean_b, c.result.p) for c in compare(java, ours) if c.result.p < ALPHA]
    assert not failed


def test_streams_are_reproducible_and_independent_across_seeds_and_keys():
    a = RunContext(seed=1)
    first = [math_random(a, "SquiggleBallSim", i, "heading").next_double() for i in range(6)]
    again = [math_random(RunContext(seed=1), "SquiggleBallSim", i, "heading").next_double() for i in range(6)]
    assert first == again
    # the old scheme's flaw: first draws of nearby seeds were all about 0.731
    by_seed = [math_random(RunContext(seed=s), "SquiggleBallSim", 20, "heading").next_double() for s in range(1, 21)]
    assert max(by_seed) - min(by_seed) > 0.5
    assert max(first) - min(first) > 0.3


def test_a_stream_carries_on_across_trials_and_one_stream_serves_everyone():
    ctx = RunContext(seed=5)
    rng = math_random(ctx, "DoogHomoG", 7, "stuck heading")
    assert math_random(ctx, "DoogHomoG", 7, "stuck heading") is rng
    assert math_random(ctx, "DoogHomoG", 8, "stuck heading") is not rng
    one = use_one_stream(RunContext(seed=5), 42)
    assert one.next_double() == pytest.approx(0.7275636800328681, abs=0)  # java.util.Random(42).nextDouble()


def test_squiggle_balls_set_off_in_scattered_directions():
    scene = dsc.load(str(DATA / "Forage" / "forage.dsc"))
    for seed in (1, 2, 3):
        kernel = Kernel(scene, seed=seed, timeout=100, math="exact")
        kernel.start_trial()
        headings = [o.velocity.t for o in kernel.world.objects if type(o).__name__ == "SquiggleBallSim"]
        assert len(headings) == 6
        assert max(headings) - min(headings) > 1.0  # the old seeding: all within 2 degrees

