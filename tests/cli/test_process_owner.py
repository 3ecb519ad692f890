"""``tbsim run`` moves its start-up objects out of the cycle collector (gc.freeze) only when tbsim
owns the process: a Python caller of ``tbsim.cli.main(argv)`` keeps its collector as it was, and
the game is the same either way."""

from __future__ import annotations

import gc
import os
import subprocess
import sys
from pathlib import Path

from tbsim.cli import main

REPO = Path(__file__).resolve().parents[2]
STOCK = str(REPO / "descriptions" / "robocup.dsc")


def test_a_python_caller_keeps_its_collector(capsys):
    before = gc.get_freeze_count()
    assert main(["run", STOCK, "--timeout", "1000"]) == 0
    assert gc.get_freeze_count() == before
    assert capsys.readouterr().out.splitlines()[-1].startswith("trial 1: 21 steps")


def test_the_program_freezes_its_start_up_and_plays_the_same_game():
    code = ("import gc, sys; sys.argv = ['tbsim', 'run', sys.argv[1], '--timeout', '1000']\n"
            "from tbsim.cli import main\nstatus = main()\nprint(gc.get_freeze_count() > 0)\n")
    proc = subprocess.run([sys.executable, "-c", code, STOCK], capture_output=True, text=True,
                          env=dict(os.environ, PYTHONPATH=str(REPO)), timeout=300)
    assert proc.returncode == 0, proc.stderr
    lines = proc.stdout.splitlines()
    assert lines[-2].startswith("trial 1: 21 steps") and lines[-1] == "True"
