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


def test_dqn_example_is_valid_python() -> None:
    """The Stable-Baselines3 example is not run (SB3 and torch are too heavy for the test extras;
    an always-skipping run pinned nothing): it must at least compile."""
    source = (EXAMPLES / "train_shooter_dqn.py").read_text(encoding="utf-8")
    compile(source, "train_shooter_dqn.py", "exec")
    assert "stable_baselines3" in source
