"""The Book exercises (GainsDemo, GainsDemo2) against TeamBots 2.0e traces (data/README.md).

The robot's position, body and turret heading every 10 steps (50 for the button runs) must equal
the Java run's bit for bit. Java draws the noise schema's first timer and heading from the
unseeded ``Math.random()``: the trace harness seeded that generator (``-Dmathseed``), and the
replay seeds tbsim's stand-in (``context.java_random("Math.random", ...)``) with the same number,
so the whole course is deterministic and compared. Java's ParamBox window cannot open headless;
the harness replaced it by a class returning fixed values (as if a user had set them and pressed
a button), and tbsim reads the same values from options.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from trace_kit import read_trace, replay

DATA = Path(__file__).parent / "data"

CASES = [
    # (scene, trace, Math.random seed, options = the window's values)
    ("exercise2.1", "exercise2.1", 21, {}),
    ("exercise2.3", "exercise2.3", 23, {}),
    ("exercise2.4", "exercise2.4", 24, {}),
    ("exercise2.4", "exercise2.4-winner-take-all", 24, {"operator": "winner-take-all"}),
    ("exercise2.4", "exercise2.4-winner-noise", 28, {"operator": "winner-take-all", "noisegain": "1.5"}),
    # three changed gains: three rebuilds in the first step, each drawing on Math.random
    ("exercise2.1", "exercise2.1-gains", 25, {"mtggain": "0.5", "noisegain": "0.6", "avoidgain": "1.5"}),
    ("exercise2.1", "exercise2.1-stop", 26, {"button": "stop"}),
    ("exercise2.1", "exercise2.1-reset", 27, {"button": "reset"}),
]


@pytest.mark.parametrize("scene, trace, math_seed, options", CASES, ids=[c[1] for c in CASES])
def test_the_robot_follows_the_teambots_trace_exactly(monkeypatch, scene, trace, math_seed, options):
    problems = replay(DATA / "Book" / f"{scene}.dsc", DATA / f"{trace}.trace", monkeypatch,
                      math_seed, options)
    assert problems == []


def test_stop_and_reset_keep_the_robot_at_the_start():
    for name in ("exercise2.1-stop", "exercise2.1-reset"):
        _, frames = read_trace(DATA / f"{name}.trace")
        assert all(f[1][:2] == (0.0, 0.0) for f in frames.values())


def test_the_operators_drive_different_courses():
    _, wsum = read_trace(DATA / "exercise2.4.trace")
    _, wta = read_trace(DATA / "exercise2.4-winner-take-all.trace")
    assert wsum[400][1] != wta[400][1]
