"""The built-in plugins register names, not classes: building the registry imports no team, robot
or world-object module, and each lazily registered name still means the class it always meant."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

from tbsim.plugins import AUTOLOAD_ENV, LazyClasses, build_registry, lazy, may_have_entry_points

REPO = Path(__file__).resolve().parents[2]


def test_objects_and_robots_are_registered_under_their_classes_java_names():
    registry = build_registry()
    checked = 0
    for entry in registry.entries():
        if entry.kind == "control" or entry.alias_of is not None:
            continue
        cls = entry.factory.resolve() if isinstance(entry.factory, lazy) else entry.factory
        assert getattr(cls, "java_name", entry.name) == entry.name, entry
        checked += 1
    assert checked >= 30


def test_building_the_registry_imports_none_of_the_registered_modules():
    code = (
        "import sys\n"
        "from tbsim.plugins import build_registry\n"
        "registry = build_registry()\n"
        "targets = {e.factory.target.partition(':')[0] for e in registry.entries()\n"
        "           if hasattr(e.factory, 'target')}\n"
        "print(len(targets), sorted(t for t in targets if t in sys.modules), 'numpy' in sys.modules)\n"
    )
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=REPO,
                          env=dict(os.environ, PYTHONPATH=str(REPO), **{AUTOLOAD_ENV: "1"}), timeout=300)
    assert proc.returncode == 0, proc.stderr
    count, imported, numpy = proc.stdout.split(" ", 1)[0], *proc.stdout.split(" ", 1)[1].rsplit(" ", 1)
    assert int(count) > 40
    assert imported == "[]"
    assert numpy.strip() == "False"


def test_lazy_classes_is_a_mapping_of_classes():
    table = LazyClasses({"Idle": "tbsim.soccer.builtins:IdleControlSystem"})
    assert list(table) == ["Idle"] and len(table) == 1
    assert table["Idle"].__name__ == "IdleControlSystem"
    assert table.factory("Idle").resolve() is table["Idle"]


def test_entry_point_prescan_finds_a_declared_group_and_no_absent_one(tmp_path, monkeypatch):
    dist = tmp_path / "myplugin-1.0.dist-info"
    dist.mkdir()
    (dist / "entry_points.txt").write_text("[tbsim.plugins]\nmine = myplugin.plugin\n")
    from importlib.machinery import PathFinder

    standard = [f for f in sys.meta_path if f is PathFinder or not hasattr(f, "find_distributions")]
    monkeypatch.setattr(sys, "meta_path", standard)  # other tests may have added finders
    monkeypatch.setattr(sys, "path", [str(tmp_path)])
    assert may_have_entry_points("tbsim.plugins")
    assert not may_have_entry_points("no.such.group")
    monkeypatch.setattr(sys, "path", [str(tmp_path / "missing")])
    assert not may_have_entry_points("tbsim.plugins")

    class MetadataFinder:  # a finder with its own distributions: only the full scan sees them
        def find_distributions(self, context=None):
            return iter(())

    monkeypatch.setattr(sys, "meta_path", [*standard, MetadataFinder()])
    assert may_have_entry_points("no.such.group")
