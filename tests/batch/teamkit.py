"""Small team modules for --path tests, written into a temporary directory."""

from __future__ import annotations

import textwrap
from pathlib import Path

ROBOCUP = str(Path(__file__).resolve().parents[2] / "descriptions" / "robocup.dsc")

CRASH_TEAM = textwrap.dedent('''
    from tbsim.kernel.control import OK, ControlSystem

    class CrashTeam(ControlSystem):
        """Raises on its first step when its control seed is even; stands still otherwise."""

        def step(self):
            if self.seed % 2 == 0:
                raise RuntimeError("boom")
            return OK
''')

RUNAWAY_TEAM = textwrap.dedent('''
    import time
    from tbsim.kernel.control import OK, ControlSystem

    class RunawayTeam(ControlSystem):
        """Never returns from step() when its control seed is even."""

        def step(self):
            while self.seed % 2 == 0:
                time.sleep(0.05)
            return OK
''')

GATE_TEAM = textwrap.dedent('''
    import os
    import time
    from tbsim.kernel.control import OK, ControlSystem

    class GateTeam(ControlSystem):
        """Stands still; in games of seed 3 and above, waits on its first step until {gate!r} exists
        (so a batch cannot finish before the test lets it)."""

        def step(self):
            while self.context.seed >= 3 and not os.path.exists({gate!r}):
                time.sleep(0.05)
            return OK
''')


def gate_team_dir(tmp_path: Path, gate: Path) -> str:
    """A --path directory with ``GateTeam``, which holds games of seed ≥ 3 until ``gate`` exists."""
    d = tmp_path / "gate-teams"
    d.mkdir(exist_ok=True)
    (d / "GateTeam.py").write_text(GATE_TEAM.format(gate=str(gate)))
    return str(d)


def team_dir(tmp_path: Path) -> str:
    d = tmp_path / "teams"
    d.mkdir(exist_ok=True)
    (d / "CrashTeam.py").write_text(CRASH_TEAM)
    (d / "RunawayTeam.py").write_text(RUNAWAY_TEAM)
    return str(d)
