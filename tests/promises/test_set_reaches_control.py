"""``--set K=V`` reaches every control system, in ``tbsim run`` and in ``tbsim batch`` (whose games
play in worker processes): a team from a ``--path`` directory writes the value it was given, per
game seed and robot, where the test can read it."""

from __future__ import annotations

import csv
import os
import subprocess
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
STOCK = REPO / "descriptions" / "robocup.dsc"

PROBE_TEAM = '''
from pathlib import Path

from tbsim.kernel.control import OK, ControlSystem


class ProbeTeam(ControlSystem):
    """Writes its options' ``probe`` value to probe_dir/seed<S>-robot<N>.txt; stands still."""

    def configure(self):
        out = Path(self.options["probe_dir"]) / f"seed{self.context.seed}-robot{self.robot.id}.txt"
        out.write_text(self.options.get("probe", "<not set>"))

    def step(self):
        return OK
'''

#: robocup.dsc: 6 objects, then West's five robots (ids 6-10) and East's (11-15)
WEST_IDS = range(6, 11)


def _tbsim(tmp_path: Path, *args: str) -> subprocess.CompletedProcess[str]:
    teams = tmp_path / "teams"
    teams.mkdir(exist_ok=True)
    (teams / "ProbeTeam.py").write_text(PROBE_TEAM)
    env = dict(os.environ, PYTHONPATH=str(REPO))
    return subprocess.run([sys.executable, "-P", "-m", "tbsim", *args, "--path", str(teams)], cwd=tmp_path,
                          env=env, capture_output=True, text=True, timeout=600)


def _written(probe: Path) -> dict[str, str]:
    return {p.name: p.read_text() for p in sorted(probe.iterdir())}


def test_set_reaches_the_control_systems_of_a_run(tmp_path):
    probe = tmp_path / "probe"
    probe.mkdir()
    scene = tmp_path / "scene.dsc"
    scene.write_text(STOCK.read_text(encoding="latin-1").replace("AIKHomoG", "ProbeTeam"), encoding="latin-1")
    proc = _tbsim(tmp_path, "run", str(scene), "--timeout", "100", "--seed", "4",
                  "--set", "probe=hello=world", "--set", f"probe_dir={probe}")
    assert proc.returncode == 0, proc.stderr
    # the first '=' splits: the value keeps the rest
    assert _written(probe) == {f"seed4-robot{i}.txt": "hello=world" for i in WEST_IDS}


def test_set_reaches_the_control_systems_of_every_batch_game(tmp_path):
    probe = tmp_path / "probe"
    probe.mkdir()
    out = tmp_path / "b.csv"
    proc = _tbsim(tmp_path, "batch", str(STOCK), "--west", "ProbeTeam", "--seeds", "1-3", "--timeout", "100",
                  "--jobs", "2", "--set", "probe=42", "--set", f"probe_dir={probe}", "--out", str(out))
    assert proc.returncode == 0, proc.stderr
    assert _written(probe) == {f"seed{s}-robot{i}.txt": "42" for s in (1, 2, 3) for i in WEST_IDS}
    with open(out, newline="") as f:
        rows = list(csv.DictReader(f))
    assert [r["status"] for r in rows] == ["ok"] * 3
    assert all("probe=42" in r["options"] for r in rows)
