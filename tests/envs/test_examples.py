"""The Gymnasium training examples in docs/examples/gym keep working (short runs)."""

from __future__ import annotations

import runpy
import sys
from pathlib import Path

import pytest

pytest.importorskip("gymnasium")

EXAMPLES = Path(__file__).resolve().parents[2] / "docs" / "examples" / "gym"


def run_example(name: str, args: list[str], monkeypatch) -> None:
    monkeypatch.setattr(sys, "argv", [name, *args])
    runpy.run_path(str(EXAMPLES / name), run_name="__main__")


def test_sarsa_example_matches_the_native_run(monkeypatch, capsys):
    run_example("train_shooter_sarsa.py", ["--episodes", "20", "--report-every", "10",
                                           "--check-native"], monkeypatch)
    out = capsys.readouterr().out
    assert "episodes    10-   19" in out and "identical returns" in out


def test_dqn_example(monkeypatch, capsys):
    pytest.importorskip("stable_baselines3")
    run_example("train_shooter_dqn.py", ["--timesteps", "1200", "--eval-episodes", "3"],
                monkeypatch)
    assert "greedy DQN mean return" in capsys.readouterr().out
