"""TeamBots' stock ``commdemo.dsc``: BriSpec (named ``JavaSoccer.teams.BriSpec``) vs CommTeam.

TeamBots 2.0e itself cannot load the file: its classes have no package, so Java stops with
"unable to find class 'JavaSoccer.teams.BriSpec'". tbsim registers the packaged names as aliases,
so the stock file runs. The Java reference (``data/java_commdemo_teams1.json``) was made from a
copy with the bare class names; it holds the ball's and robots' positions (and steering) after
every 25th step of the first 500, which tbsim must reproduce exactly.

``commdemo_east_schemademo`` is the same scene with SchemaDemo on the East lines: it pins the
BriSpec half on commdemo's own field (plain ball, no seed statement, ``time 2.0``) independently of
CommTeam. The full scene needs CommTeam (ported separately); its tests skip while it is missing
(``stock.STOCK_ALIASES`` already gives it its ``JavaSoccer.teams`` name).
"""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

from tbsim import dsc
from tbsim.kernel import Kernel
from tbsim.plugins import build_registry, make_plugin_manager

ROOT = Path(__file__).resolve().parents[2]
COMMDEMO = ROOT / "descriptions" / "commdemo.dsc"
DATA = json.loads((Path(__file__).parent / "data" / "java_commdemo_teams1.json").read_text())
TRACES = DATA["traces"]

REGISTRY = build_registry(make_plugin_manager(autoload=False))
needs_commteam = pytest.mark.skipif(
    REGISTRY.lookup("control", "CommTeam") is None,
    reason="CommTeam is not registered in this tree",
)


def _replay(scene: dsc.Scene, trace: dict) -> list:
    """Step the scene and list every position or heading that differs from the Java trace."""
    kernel = Kernel(scene, math="exact")
    kernel.start_trial()
    objects = kernel.world.objects
    diffs = []
    last = max(int(s) for s in trace)
    for step in range(1, last + 1):
        kernel.step()
        snapshot = trace.get(str(step))
        if snapshot is None:
            continue
        for oid, java in snapshot.items():
            o = objects[int(oid)]
            mine = [o.x, o.y] + ([o.get_steer_heading()] if len(java) == 3 else [])
            if [repr(v) for v in mine] != [repr(v) for v in java]:
                diffs.append((step, int(oid), mine, java))
    return diffs


def test_the_stock_file_names_brispec_with_a_package_tbsim_resolves():
    scene = dsc.load(COMMDEMO)
    west = [r.control_class for r in scene.robots][:5]
    assert west == ["JavaSoccer.teams.BriSpec"] * 5
    brispec = REGISTRY.lookup("control", "BriSpec")
    assert brispec is not None
    assert REGISTRY.lookup("control", "JavaSoccer.teams.BriSpec") is brispec


def test_brispec_on_the_commdemo_field_matches_java_for_500_steps():
    text = COMMDEMO.read_text(encoding="latin-1").replace("JavaSoccer.teams.CommTeam", "SchemaDemo")
    scene = dsc.parse_text(text, str(COMMDEMO))
    assert _replay(scene, TRACES["commdemo_east_schemademo"]) == []


@needs_commteam
def test_stock_commdemo_matches_java_for_500_steps():
    assert _replay(dsc.load(COMMDEMO), TRACES["commdemo"]) == []


@needs_commteam
def test_stock_commdemo_runs_from_the_command_line():
    proc = subprocess.run(
        [sys.executable, "-P", "-m", "tbsim", "run", str(COMMDEMO), "--timeout", "5000"],
        capture_output=True, text=True, cwd=ROOT,
    )
    assert proc.returncode == 0, proc.stderr
    assert "Traceback" not in proc.stderr
