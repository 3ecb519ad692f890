"""The pure-Python math plays the same games: the stock robocup.dsc game in exact math with the
compiled fdlibm switched off (``TBSIM_NO_COMPILED_MATH=1``, a fresh process, so nothing compiled
was loaded before) gives Java's result, stock-teams §10.2 (fdlibm run): West 2 : 0 East after
12 001 steps, goals at 384 100 ms and 538 800 ms. About ten seconds of CPU."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
STOCK = REPO / "descriptions" / "robocup.dsc"


def test_the_stock_game_in_pure_python_math_is_javas(tmp_path):
    env = dict(os.environ, TBSIM_NO_COMPILED_MATH="1", PYTHONPATH=str(REPO))
    code = ("import json, sys; from tbsim import jmath; from tbsim.cli import main; "
            "status = main(['run', sys.argv[1], '--json', '--exact']); "
            "print(json.dumps({'implementation': jmath.implementation()})); sys.exit(status)")
    proc = subprocess.run([sys.executable, "-c", code, str(STOCK)], cwd=tmp_path, env=env,
                          capture_output=True, text=True, timeout=1800)
    assert proc.returncode == 0, proc.stderr
    run, impl = (json.loads(line) for line in proc.stdout.splitlines())
    assert impl == {"implementation": "python"}
    assert (run["seed"], run["math"]) == (3, "exact")
    (trial,) = run["trials"]
    assert (trial["west"], trial["east"]) == (2, 0)
    assert trial["goals"] == [[384100, 1, 0], [538800, 2, 0]]
    assert (trial["steps"], trial["sim_time_ms"]) == (12001, 600000)
