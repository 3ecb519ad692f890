"""docs/dsc.md, the language reference, agrees with the reader: the directive table in
``tbsim/dsc/directives.py``, the defaults of ``Settings``, and the parser (every example parses)."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from tbsim.dsc import parse_text
from tbsim.dsc.directives import ARGUMENTS
from tbsim.dsc.model import Settings

DOC = (Path(__file__).parents[2] / "docs" / "dsc.md").read_text(encoding="utf-8")
#: directives the preprocessor handles, which the statement table does not hold
PREPROCESSOR = {"define": ("name", "value")}
ALL = {**{k: tuple(n for n, _ in v) for k, v in ARGUMENTS.items()}, **PREPROCESSOR}


def _sections() -> dict[str, str]:
    parts = re.split(r"^### `([^`]+)`\n", DOC, flags=re.MULTILINE)
    return dict(zip(parts[1::2], parts[2::2]))


def _table() -> dict[str, tuple[str, str]]:
    rows = re.findall(r"^\| `([^`]+)` \| ([^|]*) \| ([^|]*) \|$", DOC, flags=re.MULTILINE)
    return {name: (args.strip(), default.strip()) for name, args, default in rows}


def test_every_directive_has_a_section_and_nothing_else_does() -> None:
    assert set(_sections()) == set(ALL)


def test_every_directive_is_in_the_summary_table_with_its_arguments() -> None:
    table = _table()
    assert set(table) == set(ALL)
    for name, names in ALL.items():
        assert table[name][0] == " ".join(names), name


@pytest.mark.parametrize("name", sorted(ALL))
def test_the_syntax_line_names_the_arguments_of_the_table(name: str) -> None:
    section = _sections()[name]
    m = re.search(r"^Syntax: `([^`]+)`$", section, flags=re.MULTILINE)
    assert m, f"{name}: no Syntax line"
    assert m.group(1).split() == [name, *ALL[name]]


def _text(value: object) -> str:
    if isinstance(value, bool):
        return "on" if value else "off"
    if isinstance(value, tuple):
        return " ".join(_text(v) for v in value)
    if isinstance(value, float) and value.is_integer() and value != 1.0:
        return str(int(value))
    return str(value)


#: directive -> the Settings field it sets
FIELDS = {
    "bounds": "bounds", "seed": "seed", "time": "time", "timeout": "timeout",
    "timestep": "timestep", "maxtimestep": "timestep", "trials": "trials",
    "background": "background", "graphics": "graphics",
    "view_robot_trails": "view_robot_trails", "view_robot_IDs": "view_robot_ids",
    "view_robot_state": "view_robot_state", "view_object_info": "view_object_info",
    "view_icons": "view_icons", "vision_noise": "vision_noise",
}


@pytest.mark.parametrize("name", sorted(FIELDS))
def test_the_documented_default_is_the_readers(name: str) -> None:
    value = getattr(Settings(), FIELDS[name])
    expected = f"x{value:06X}" if name == "background" else _text(value)
    assert _table()[name][1] == expected


def _examples() -> list[str]:
    return re.findall(r"^```dsc\n(.*?)^```$", DOC, flags=re.MULTILINE | re.DOTALL)


def test_every_directive_section_has_an_example() -> None:
    for name, section in _sections().items():
        assert "```dsc\n" in section, name


@pytest.mark.parametrize("index", range(len(_examples())))
def test_every_example_parses(index: int) -> None:
    text = _examples()[index]
    scene = parse_text(text, "example.dsc")
    ucm = {"logtime", "logfilename", "westname", "eastname"}
    for warning in scene.warnings:  # only the fork's directives warn, as documented
        assert any(word in warning.message for word in ucm), warning.message
