"""A .dsc never imports a module it does not name as a registered class or a ``--path`` file: a
module with a side effect on ``sys.path``, named in a robot line (bare or dotted), is never
imported, by ``run``, ``check`` or ``batch``. The side effect (a marker file) is what is checked,
so a fallback that imported the module and then rejected the class would fail here."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
STOCK = REPO / "descriptions" / "robocup.dsc"

SIDE_EFFECT = '''
from pathlib import Path

Path({marker!r}).write_text("imported")

from tbsim.kernel.control import OK, ControlSystem


class SideFx(ControlSystem):
    def step(self):
        return OK
'''


@pytest.fixture
def side_effect_module(tmp_path: Path) -> tuple[Path, Path]:
    """(directory holding ``sidefx.py``, the marker file its import would write)."""
    site = tmp_path / "site"
    site.mkdir()
    marker = tmp_path / "imported.marker"
    (site / "sidefx.py").write_text(SIDE_EFFECT.format(marker=str(marker)))
    return site, marker


@pytest.mark.parametrize("name", ["sidefx", "sidefx.SideFx", "SideFx"])
@pytest.mark.parametrize("command", [["run", "--timeout", "100"], ["check"],
                                     ["batch", "--seeds", "1", "--timeout", "100", "--out", "OUT"]])
def test_a_module_named_in_a_robot_line_is_never_imported(side_effect_module, tmp_path, name, command):
    site, marker = side_effect_module
    scene = tmp_path / "scene.dsc"
    scene.write_text(STOCK.read_text(encoding="latin-1").replace("AIKHomoG", name, 1), encoding="latin-1")
    argv = [a.replace("OUT", str(tmp_path / "b.csv")) for a in command]
    env = dict(os.environ, PYTHONPATH=os.pathsep.join([str(site), str(REPO)]))
    proc = subprocess.run([sys.executable, "-P", "-m", "tbsim", argv[0], str(scene), *argv[1:]], cwd=site,
                          env=env, capture_output=True, text=True, timeout=300)
    assert not marker.exists(), f"{name!r} was imported by tbsim {argv[0]}"
    assert proc.returncode == 2, proc.stderr
    report = proc.stdout + proc.stderr
    assert f"unable to find control system class '{name}'" in report
    assert "Traceback" not in report
    # the module is importable from there: the test would see an import
    probe = subprocess.run([sys.executable, "-c", "import sidefx"], cwd=site, env=env, timeout=60)
    assert probe.returncode == 0 and marker.exists()
