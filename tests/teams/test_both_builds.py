"""The stock reference game (AIKHomoG vs SchemaDemo, seed 3) is Java's game in both builds.

The rest of the suite runs whichever build is installed (compiled where ``pip install`` could
build the extensions); this test plays the game once more in a fresh process of each build: the
installed one as it is, and the pure-Python twins (``TBSIM_PURE_PYTHON=1``). Both must give Java's
score and goal times (stock-teams §10.2), and each process must say which build it ran.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

import tbsim
from reference_values import GAME_RESULTS, STOCK_GAME_GOALS_MS

GAME = """
import json, sys, tbsim
result = tbsim.run(sys.argv[1])
print(tbsim.build())
print(json.dumps(result.to_json_dict()))
"""


def _play(stock: Path, **env: str) -> tuple[str, dict]:
    out = subprocess.run([sys.executable, "-P", "-c", GAME, str(stock)], env={**os.environ, **env},
                         capture_output=True, text=True, timeout=600, check=False)
    assert out.returncode == 0, out.stderr
    build, result = out.stdout.splitlines()[-2:]
    return build, json.loads(result)


@pytest.mark.slow
@pytest.mark.parametrize("pure", [False, True], ids=["installed-build", "pure-python"])
def test_stock_reference_game_in_each_build(pure: bool) -> None:
    stock = Path(tbsim.__file__).resolve().parent / "descriptions" / "robocup.dsc"
    if not stock.is_file():  # an uninstalled checkout keeps descriptions/ beside tbsim/
        stock = Path(tbsim.__file__).resolve().parents[1] / "descriptions" / "robocup.dsc"
    build, result = _play(stock, TBSIM_PURE_PYTHON="1" if pure else "")
    if pure:
        assert build == "pure-Python build: TBSIM_PURE_PYTHON is set"
    elif not tbsim.pure_python_requested():
        assert build == tbsim.build()  # this process's build, which the rest of the suite ran
    else:
        assert "TBSIM_PURE_PYTHON" not in build  # the installed build, whatever it is
    (trial,) = result["trials"]
    assert trial["steps"] == 12001
    assert (trial["west"], trial["east"]) == GAME_RESULTS[("AIKHomoG", "SchemaDemo", 3)]
    assert [g[0] for g in trial["goals"]] == list(STOCK_GAME_GOALS_MS)
