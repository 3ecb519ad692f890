"""Each run owns its state (RunContext): kernels in one process do not interfere.

The facts: a kernel stepped alone gives some world; interleaving it step by step with another
kernel (in the other math mode, or learning the same scenario) must give exactly that world, and
a batch of learning games gives the same rows whatever the number of workers and the backend,
each equal to the game played alone in a fresh kernel.
"""

from __future__ import annotations

import csv
import importlib.util
from pathlib import Path

import pytest

import tbsim
from tbsim.cli import main
from tbsim.controllers.learning import store

ROOT = Path(__file__).resolve().parents[2]
STOCK = str(ROOT / "descriptions" / "robocup.dsc")
SHOOTING = str(ROOT / "descriptions" / "shooting.dsc")
INTERCEPTION = str(ROOT / "descriptions" / "interception.dsc")


def state(kernel: tbsim.Kernel) -> list[tuple[float, ...]]:
    """Every object's position and (robots) steering, bit for bit (floats compare exactly)."""
    return [(o.x, o.y, getattr(o, "steer_heading", 0.0)) for o in kernel.world.objects]


def alone(scene, steps: int, **kw) -> list[tuple[float, ...]]:
    k = tbsim.Kernel(scene, **kw)
    for _ in range(steps):
        k.step()
    return state(k)


def test_interleaved_kernels_in_different_math_modes_equal_each_alone():
    scene = tbsim.load(STOCK)  # AIKHomoG v SchemaDemo: the modes part after 2 steps
    steps = 120
    exact_alone = alone(scene, steps, math="exact")
    fast_alone = alone(scene, steps, math="fast")
    assert exact_alone != fast_alone  # else this test could not see interference
    exact, fast = tbsim.Kernel(scene, math="exact"), tbsim.Kernel(scene, math="fast")
    for _ in range(steps):
        exact.step()
        fast.step()
    assert state(exact) == exact_alone
    assert state(fast) == fast_alone


def test_two_learning_kernels_keep_their_own_learners():
    scene = tbsim.load(INTERCEPTION)
    opts = {"episodes": "4", "alpha": "0.1"}
    a = tbsim.Kernel(scene, seed=1, options=opts, timeout=0)
    b = tbsim.Kernel(scene, seed=2, options=opts, timeout=0)
    for _ in range(150):
        a.step()
        b.step()
    ((name_a, la),) = store.items(a.context)
    ((name_b, lb),) = store.items(b.context)
    assert name_a == name_b and la.agent is not lb.agent  # same learner name, two agents
    solo = tbsim.Kernel(scene, seed=1, options=opts, timeout=0)
    for _ in range(150):
        solo.step()
    assert state(a) == state(solo)
    ((_, ls),) = store.items(solo.context)
    assert (la.agent.weights == ls.agent.weights).all()


def test_learners_survive_the_trials_of_one_run_only():
    scene = tbsim.load(INTERCEPTION)
    first = tbsim.Kernel(scene, seed=1, trials=2, options={"episodes": "2", "alpha": "0.1"})
    first.run()
    ((_, learner),) = store.items(first.context)
    assert learner.agent.episodes == 4  # one agent through both trials
    second = tbsim.Kernel(scene, seed=1, trials=1, options={"episodes": "2", "alpha": "0.1"})
    second.run()
    ((_, fresh),) = store.items(second.context)
    assert fresh.agent.episodes == 2  # a new run starts from a new agent


BATCH_BACKENDS = [
    "process",
    pytest.param("dask", marks=pytest.mark.skipif(
        importlib.util.find_spec("distributed") is None, reason="dask[distributed] not installed")),
]


def _rows(path: Path) -> list[dict[str, str]]:
    with open(path, newline="") as f:
        return [{k: v for k, v in r.items() if k != "wall_s"} for r in csv.DictReader(f)]


@pytest.mark.parametrize("backend", BATCH_BACKENDS)
def test_a_learning_batch_is_the_same_whatever_the_jobs_and_backend(backend, tmp_path, capsys):
    common = ["batch", SHOOTING, "--seeds", "1-6", "--set", "episodes=3", "--set", "alpha=0.1",
              "--timeout", "100000", "--no-progress", "--backend", backend]
    assert main([*common, "--jobs", "1", "--out", str(tmp_path / "j1.csv")]) == 0
    assert main([*common, "--jobs", "2", "--out", str(tmp_path / "j2.csv")]) == 0
    one, two = _rows(tmp_path / "j1.csv"), _rows(tmp_path / "j2.csv")
    assert one == two
    # and each game is the game a fresh kernel plays alone
    scene = tbsim.load(SHOOTING)
    for row in one:
        solo = tbsim.run(scene, seed=int(row["seed"]), timeout=100000,
                         options={"episodes": 3, "alpha": 0.1})
        (trial,) = solo.trials
        assert (int(row["steps"]), int(row["sim_time_ms"])) == (trial.steps, trial.sim_time_ms)
    assert len({r["steps"] for r in one}) > 1  # the seeds play different games
