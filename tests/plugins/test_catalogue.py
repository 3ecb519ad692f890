"""``tbsim plugins --describe NAME`` and docs/catalogue.md, which is ``--catalogue``'s output."""

from __future__ import annotations

import json
from pathlib import Path

from tbsim.cli import main
from tbsim.commands._catalogue import NOTES
from tbsim.dsc.directives import ARGUMENTS
from tbsim.plugins import build_registry, make_plugin_manager

REPO = Path(__file__).parents[2]
REGENERATE = "tbsim plugins --catalogue --builtin-only > docs/catalogue.md"


def test_the_catalogue_in_docs_is_the_commands_output(capsys) -> None:
    assert main(["plugins", "--catalogue", "--builtin-only"]) == 0
    generated = capsys.readouterr().out
    written = (REPO / "docs" / "catalogue.md").read_text(encoding="utf-8")
    assert written == generated, f"docs/catalogue.md is out of date; regenerate it: {REGENERATE}"


def test_the_catalogue_has_every_builtin_class(capsys) -> None:
    assert main(["plugins", "--catalogue", "--builtin-only"]) == 0
    text = capsys.readouterr().out
    registry = build_registry(make_plugin_manager(autoload=False))
    for entry in registry.entries():
        if entry.alias_of is None:
            assert f"\n## {entry.name}\n" in text


def test_describe_a_control_system(capsys) -> None:
    assert main(["plugins", "--describe", "LearningInterceptor", "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    assert d["kind"] == "control" and d["robot_kind"] == "SocSmall"
    assert d["aliases"] == ["tbsim.controllers.learning.LearningInterceptor"]
    options = {o["name"]: o for o in d["options"]}
    assert options["alpha"]["default"] == "0.007"  # the interceptor's own α
    assert options["gamma"]["type"] == "float in [0, 1]"
    assert d["doc"].startswith("Ball interception with Sarsa")


def test_describe_by_alias_names_the_java_class(capsys) -> None:
    assert main(["plugins", "--describe", "GolfBallNoiseSim"]) == 0
    out = capsys.readouterr().out
    assert out.startswith("EDU.gatech.cc.is.simulation.GolfBallNoiseSim\n")
    assert "* also called: GolfBallNoiseSim" in out
    assert "| visionclass | 3 makes it the ball" in out
    assert "Options: none" in out


def test_describe_a_linear_object_shows_the_linearobject_statement(capsys) -> None:
    assert main(["plugins", "--describe", "LinearObstacleSim"]) == 0
    out = capsys.readouterr().out
    assert "`linearobject EDU.cmu.cs.coral.simulation.LinearObstacleSim x1 y1 x2 y2 radius" in out
    assert "| radius | half-width (m) |" in out


def test_an_undeclared_class_says_its_keys_cannot_be_checked(capsys) -> None:
    assert main(["plugins", "--describe", "ControlSystemRescueVan"]) == 0
    assert "Options: not declared, so `tbsim check` cannot check" in capsys.readouterr().out


def test_an_unknown_name_gets_a_suggestion(capsys) -> None:
    assert main(["plugins", "--describe", "Socsmallsim"]) == 2
    assert "did you mean 'SocSmallSim'" in capsys.readouterr().err


def test_every_note_is_about_a_registered_class_and_a_real_argument() -> None:
    registry = build_registry(make_plugin_manager(autoload=False))
    canonical = {e.name: e for e in registry.entries() if e.alias_of is None}
    for name, notes in NOTES.items():
        assert name in canonical, name
        factory = canonical[name].factory
        cls = factory.resolve() if hasattr(factory, "resolve") else factory
        statement = "robot" if canonical[name].kind == "robot" else (
            "linearobject" if hasattr(cls, "init_linear") else "object")
        assert set(notes) <= {arg for arg, _ in ARGUMENTS[statement]}, name
