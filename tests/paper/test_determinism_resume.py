"""Determinism (same seed, same CSV), save/load of learners, and resume after an interruption."""

from __future__ import annotations

import numpy as np
import pytest

from tbsim.cli import main
from tbsim.errors import TbsimError
from tbsim.experiments.runner import LearningRunSpec, execute_run
from tbsim.scenarios.referee import EpisodeReferee

from tbsim.controllers.learning import store

from paperkit import INTERCEPTION, SHOOTING, run_episodes, start

LEARN = ["--alpha", "0.05", "--episodes", "6", "--runs", "2", "--seed", "11", "--quiet"]


def test_same_seed_same_csv_whatever_the_number_of_workers(tmp_path) -> None:  # type: ignore[no-untyped-def]
    a, b, c = tmp_path / "a", tmp_path / "b", tmp_path / "c"
    assert main(["learn", INTERCEPTION, *LEARN, "--out", str(a), "--jobs", "1"]) == 0
    assert main(["learn", INTERCEPTION, *LEARN, "--out", str(b), "--jobs", "2"]) == 0
    assert main(["learn", INTERCEPTION, *LEARN[:-2], "12", "--quiet", "--out", str(c),
                 "--jobs", "1"]) == 0
    text = (a / "episodes.csv").read_text()
    assert text == (b / "episodes.csv").read_text()
    assert text != (c / "episodes.csv").read_text()  # another seed, other episodes
    lines = text.splitlines()
    assert lines[0].startswith("run,episode,reward,steps,outcome,seed,episode_seed,")
    assert len(lines) == 1 + 2 * 6
    assert {ln.split(",")[5] for ln in lines[1:]} == {"11", "12"}  # run r has seed 11 + r


def test_runs_are_independent_of_their_order() -> None:
    first = execute_run(LearningRunSpec(SHOOTING, 1, 7, 5, (("alpha", "0.1"),)))
    execute_run(LearningRunSpec(SHOOTING, 0, 3, 5, (("alpha", "0.1"),)))
    again = execute_run(LearningRunSpec(SHOOTING, 1, 7, 5, (("alpha", "0.1"),)))
    assert first.rows == again.rows


class _Interrupted(Exception):
    pass


def test_resume_is_identical_to_an_uninterrupted_run(tmp_path, monkeypatch) -> None:  # type: ignore[no-untyped-def]
    opts = (("alpha_per_weight", "0.02"),)
    whole = execute_run(LearningRunSpec(INTERCEPTION, 0, 5, 9, opts, out_dir=str(tmp_path / "whole")))
    spec = LearningRunSpec(INTERCEPTION, 0, 5, 9, opts, out_dir=str(tmp_path / "cut"), checkpoint_every=3)
    real = EpisodeReferee._finish

    def crash_after_7(self, outcome, reward, truncated):  # type: ignore[no-untyped-def]
        real(self, outcome, reward, truncated)
        if self.episode == 7:
            raise _Interrupted()

    monkeypatch.setattr(EpisodeReferee, "_finish", crash_after_7)
    with pytest.raises(_Interrupted):
        execute_run(spec)
    monkeypatch.setattr(EpisodeReferee, "_finish", real)
    rows = (tmp_path / "cut" / "runs" / "run000.csv").read_text().splitlines()
    assert len(rows) == 1 + 7  # rows past the checkpoint at 6 are there before the resume
    resumed = execute_run(spec)
    assert resumed.resumed_from == 6 and resumed.new_episodes == 3
    w = (tmp_path / "whole" / "runs" / "run000.csv").read_text()
    assert (tmp_path / "cut" / "runs" / "run000.csv").read_text() == w
    a = np.load(tmp_path / "whole" / "runs" / "run000.npz")
    b = np.load(tmp_path / "cut" / "runs" / "run000.npz")
    assert np.array_equal(a["weights"], b["weights"])
    assert whole.returns[-3:] == resumed.returns


def test_learn_resumes_and_extends(tmp_path) -> None:  # type: ignore[no-untyped-def]
    out = tmp_path / "r"
    args = ["learn", SHOOTING, "--alpha", "0.1", "--runs", "1", "--seed", "2", "--quiet",
            "--out", str(out)]
    assert main([*args, "--episodes", "4"]) == 0
    assert main([*args, "--episodes", "8"]) == 0
    ref = tmp_path / "ref"
    assert main([*args[:-1], str(ref), "--episodes", "8"]) == 0
    assert (out / "episodes.csv").read_text() == (ref / "episodes.csv").read_text()


def test_saved_weights_load_into_tbsim_run_and_are_checked(tmp_path, capsys) -> None:  # type: ignore[no-untyped-def]
    out = tmp_path / "w"
    assert main(["learn", INTERCEPTION, "--alpha", "0.05", "--episodes", "3", "--seed", "1",
                 "--quiet", "--out", str(out)]) == 0
    weights = out / "runs" / "run000.npz"
    saved = np.load(weights)["weights"]
    assert np.count_nonzero(saved) > 0  # three learning episodes moved them off zero
    kernel, _, ref = start(INTERCEPTION, 1, episodes=2, load_weights=weights, learning="false")
    (_, learner), = store.items(kernel.context)
    assert np.array_equal(learner.agent.weights, saved)  # the file's weights, not a fresh agent's
    kernel.run_trial()
    assert len(ref.records) == 2
    assert np.array_equal(learner.agent.weights, saved)  # learning=false: played, not changed
    with pytest.raises(TbsimError, match="load_weights"):
        run_episodes(SHOOTING, 1, seed=1, load_weights=weights)


def test_weights_persist_across_episodes_and_trials() -> None:
    from tbsim import dsc
    from tbsim.controllers.learning import store
    from tbsim.kernel import Kernel

    k = Kernel(dsc.load(INTERCEPTION), seed=1, trials=2, options={"episodes": "3", "alpha": "0.1"})
    k.run()
    (name, learner), = store.items(k.context)
    assert learner.agent.episodes == 6  # one agent through both trials
    assert np.count_nonzero(learner.agent.weights) > 0
