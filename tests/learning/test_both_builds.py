"""A learning run writes the same episode CSV in both builds (issue 14: compiled == pure).

The learning path's compiled loops (grid coder, sparse traces, weight-row reads) replace numpy
calls only in the compiled build; both must give the same rewards, lengths and outcomes bit for
bit. Each scenario runs once in a fresh process of the installed build and once with the
pure-Python twins (``TBSIM_PURE_PYTHON=1``); the two ``episodes.csv`` files must be identical.
"""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

import tbsim

LEARN = """
import sys, tbsim
from tbsim.cli import main
print(tbsim.build(), file=sys.stderr)
sys.exit(main(["learn", sys.argv[1], "--episodes", "60", "--out", sys.argv[2], "--jobs", "1",
               "--quiet"]))
"""


def _description(name: str) -> Path:
    here = Path(tbsim.__file__).resolve()
    for root in (here.parent, here.parents[1]):  # installed package, or the checkout
        if (root / "descriptions" / name).is_file():
            return root / "descriptions" / name
    pytest.skip(f"descriptions/{name} not found")


def _learn(description: Path, out: Path, pure: bool) -> bytes:
    env = {**os.environ, "TBSIM_PURE_PYTHON": "1" if pure else ""}
    run = subprocess.run([sys.executable, "-P", "-c", LEARN, str(description), str(out)], env=env,
                         capture_output=True, text=True, timeout=600, check=False)
    assert run.returncode == 0, run.stderr
    return (out / "episodes.csv").read_bytes()


@pytest.mark.parametrize("scenario", ["interception", "shooting"])
def test_episode_csv_is_the_same_in_both_builds(scenario: str, tmp_path: Path) -> None:
    description = _description(f"{scenario}.dsc")
    installed = _learn(description, tmp_path / "installed", pure=False)
    pure = _learn(description, tmp_path / "pure", pure=True)
    assert installed.count(b"\n") == 61  # header + 60 episodes
    assert installed == pure
