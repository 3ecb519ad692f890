"""A soccer game whose teams do not learn never imports numpy (it costs ~85 ms of start-up): the
learning classes and PermHomoG are registered lazily. Checked in a fresh process."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
STOCK = REPO / "descriptions" / "robocup.dsc"


def test_the_stock_game_runs_without_importing_numpy(tmp_path):
    code = ("import sys; from tbsim.cli import main; "
            "status = main(['run', sys.argv[1], '--timeout', '500']); "
            "print('numpy' in sys.modules); sys.exit(status)")
    proc = subprocess.run([sys.executable, "-c", code, str(STOCK)], cwd=tmp_path,
                          env=dict(os.environ, PYTHONPATH=str(REPO)), capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr
    lines = proc.stdout.splitlines()
    assert lines[-2].startswith("trial 1: 11 steps")
    assert lines[-1] == "False"
