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


def team_dir(tmp_path: Path) -> str:
    d = tmp_path / "teams"
    d.mkdir(exist_ok=True)
    (d / "CrashTeam.py").write_text(CRASH_TEAM)
    (d / "RunawayTeam.py").write_text(RUNAWAY_TEAM)
    return str(d)
