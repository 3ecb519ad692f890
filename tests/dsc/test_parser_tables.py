"""lark's tables for dsc.lark are written at install time (setup.py's build_ext) and loaded at run
time: the loaded parser is the one dsc.lark builds, a stale or damaged file is ignored, and no run
writes a cache anywhere (the user's home included)."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

from tbsim.dsc import grammar

REPO = Path(__file__).resolve().parents[2]
SCENES = sorted((REPO / "descriptions").glob("*.dsc"))


def _same_parser(a, b) -> None:
    def terms(p):
        return [(t.name, t.pattern.to_regexp(), t.priority) for t in p.terminals]

    assert terms(a) == terms(b)
    assert sorted(map(str, a.rules)) == sorted(map(str, b.rules))
    texts = [scene.read_text(encoding="latin-1") for scene in SCENES]
    texts += ["seed\n", "robot a b 1 2\n", "object x 1 2 3 4 x000000 x000000 2 2\n", "bounds 1 2 3 @\n"]
    for text in texts:
        for start in ("start", "preprocessor_tokens"):
            assert _outcome(a, text, start) == _outcome(b, text, start), (text[:40], start)


def _outcome(parser, text, start):
    """The tree, or the error exactly as the reader would see it."""
    try:
        return parser.parse(text, start=start)
    except Exception as exc:  # noqa: BLE001
        return type(exc).__name__, str(exc)


def test_saved_tables_load_as_the_parser_dsc_lark_builds(tmp_path):
    path = tmp_path / grammar.SERIALISED_NAME
    grammar.save_parser(str(path))
    loaded = grammar.load_serialised(str(path))
    assert loaded is not None
    _same_parser(loaded, grammar._build())


def test_stale_or_damaged_tables_are_ignored(tmp_path, monkeypatch):
    path = tmp_path / grammar.SERIALISED_NAME
    grammar.save_parser(str(path))
    monkeypatch.setattr(grammar, "grammar_text", lambda: "start: \"x\"\n")
    assert grammar.load_serialised(str(path)) is None  # built from another grammar
    monkeypatch.undo()
    path.write_bytes(path.read_bytes()[:200])
    assert grammar.load_serialised(str(path)) is None
    assert grammar.load_serialised(str(tmp_path / "missing")) is None


def test_an_installed_checkout_has_fresh_tables():
    """pip install (-e) writes them with the extensions; after editing dsc.lark, install again."""
    if not any((REPO / "tbsim" / "jmath").glob("_cfdlibm.*")):
        pytest.skip("not built: tbsim builds the parser from dsc.lark at run time")
    loaded = grammar.load_serialised(grammar.serialised_path())
    assert loaded is not None, "tbsim/dsc/dsc_parser.pickle is missing or stale: run `pip install -e .` again"


def test_reading_a_scene_writes_no_cache(tmp_path):
    home = tmp_path / "home"
    home.mkdir()
    env = dict(os.environ, HOME=str(home), XDG_CACHE_HOME=str(home / ".cache"), PYTHONPATH=str(REPO))
    code = "import sys; from tbsim import dsc; print(len(dsc.load(sys.argv[1]).entities))"
    proc = subprocess.run([sys.executable, "-c", code, str(REPO / "descriptions" / "robocup.dsc")],
                          env=env, capture_output=True, text=True, timeout=300, cwd=tmp_path)
    assert proc.returncode == 0, proc.stderr
    assert list(home.iterdir()) == []
