"""Errors: what the message says, where it points, and the files that are not scenes (spec §2.9)."""

from __future__ import annotations

from pathlib import Path

import pytest

from tbsim.dsc import load, parse_text
from tbsim.errors import TbsimError


def error_of(text: str, **options) -> TbsimError:
    with pytest.raises(TbsimError) as info:
        parse_text(text, "f.dsc", **options)
    return info.value


def test_missing_visionclass_reads_the_next_keyword() -> None:
    err = error_of("robot A B 1 2 3 x1 x2\nrobot C D 1 2 3 x1 x2 1")
    assert err.message.startswith(
        "robot: argument 8 (visionclass) must be a number, got word 'robot'"
    )
    assert (err.pos.file, err.pos.line, err.pos.col) == ("f.dsc", 2, 1)
    assert err.source_line == "robot C D 1 2 3 x1 x2 1"
    text = err.format()
    assert text.splitlines()[0].startswith("f.dsc:2:1: error: robot: argument 8 (visionclass)")
    assert text.splitlines()[-1] == "  ^"


def test_wrong_argument_type_names_the_directive_and_argument() -> None:
    err = error_of("object C 1 two 3 4 x0 x0 0")
    assert err.message == "object: argument 3 (y) must be a number, got word 'two'"
    assert (err.pos.line, err.pos.col) == (1, 12)
    err = error_of("robot R 5 0 0 0 x0 x0 1")
    assert err.message.startswith("robot: argument 2 (controlclass) must be a class name")


def test_missing_argument_at_the_end_of_the_file() -> None:
    err = error_of("seed 1\nobject C 1 2 3")
    assert err.message.startswith("object: argument 5 (radius) is missing: the file ends")
    assert (err.pos.line, err.pos.col) == (2, 1)


@pytest.mark.parametrize(
    "text, start",
    [
        ("3", "number 3 where a directive must start"),
        ('"x"', 'quoted text "x" where a directive must start'),
        ("frobnicate 3", "number 3 where a directive must start; the word 'frobnicate' before it"),
        ("seed 3 4", "seed: too many arguments: number 4 follows its last argument (seed)"),
    ],
)
def test_number_or_string_where_a_directive_belongs(text: str, start: str) -> None:
    assert error_of("// a comment\n" + text).message.startswith(start)


def test_extra_numeric_arguments() -> None:
    text = "robot R C 1 2 3 x0 x0 2 5.09 1 0\nrobot R C 1 2 3 x0 x0 2 5.09 6 0\nnull\nnull\n"
    err = error_of(text)
    assert err.message.startswith(
        "robot: too many arguments: number 5.09 follows its last argument (visionclass)"
    )
    assert "skip_extra_args" in err.message
    scene = parse_text(text, skip_extra_args=True)
    assert len(scene.robots) == 2 and scene.robots[1].vision_class == 2
    messages = [w.message for w in scene.warnings]
    assert messages[0].startswith("robot: skipped 3 extra arguments (5.09 1 0)")
    assert messages[0].endswith("[2 times, lines 1, 2]")
    assert (
        messages[1].startswith("unknown word 'null' ignored")
        and "[2 times, lines 3, 4]" in messages[1]
    )


def test_team_lists_are_not_scenes() -> None:
    err = error_of("PulpoPaulTeam t111211.PulpoPaulTeam\nAPITeam t111212.APIAttackUCMPlayer\n")
    assert err.message.startswith("looks like a tournament team list, not a scene")
    assert "'PulpoPaulTeam t111211.PulpoPaulTeam'" in err.message
    assert error_of("Equipo.ElPayoVallecano").message.startswith(
        "looks like a tournament team list"
    )


def test_unknown_words_in_a_scene_are_ignored_with_a_warning() -> None:
    scene = parse_text("frobnicate some words\nseed 3")
    assert scene.settings.seed == 3
    assert scene.warnings[0].message.startswith("unknown words 'frobnicate some words' ignored")
    assert scene.warnings[0].pos.line == 1


def test_strict_turns_warnings_into_errors() -> None:
    err = error_of("westname W\nseed 126785987", strict=True)
    assert err.message.startswith("westname: a directive of the UCM tournament fork")
    assert "(and 1 more warning)" in err.message and "--strict" in err.message
    assert err.pos.line == 1


def test_scientific_notation_corruption_is_read_as_written_with_a_warning() -> None:
    scene = parse_text("seed 126785987\ntimeout 10000000\ntime 0.0001\n", "f.dsc")
    s = scene.settings
    assert (s.seed, s.timeout, s.time) == (126785987, 10000000, 0.0001)
    first = scene.warnings[0]
    assert first.message.startswith("seed 126785987: TeamBots 2.0e reads this as seed 1")
    assert str(first.pos) == "f.dsc:1:6"
    assert scene.warnings[1].message.startswith(
        "timeout 10000000: TeamBots 2.0e reads this as timeout 1"
    )
    assert scene.warnings[2].message.startswith("time 0.0001: TeamBots 2.0e reads this as time 1.0")


def test_corruption_inside_a_statement_warns_that_arguments_shift() -> None:
    scene = parse_text("object C 0.0001 0 0 0 16777215 x0 1")
    assert scene.entities[0].x == 0.0001 and scene.entities[0].fg == 0xFFFFFF
    assert "reads this as 1.0 followed by the word E-4, which shifts" in scene.warnings[0].message
    assert "argument 6 (colour1) 16777215" in scene.warnings[1].message


def test_plain_numbers_do_not_warn() -> None:
    assert not parse_text("seed 9999999 time 0.001 timeout 600000").warnings


def test_more_than_1000_entities_warns() -> None:
    scene = parse_text("object C 0 0 0 0 x0 x0 0\n" * 1001)
    assert len(scene.entities) == 1001
    (warning,) = scene.warnings
    assert warning.pos.line == 1001 and "at most 1000" in warning.message
    assert not parse_text("object C 0 0 0 0 x0 x0 0\n" * 1000).warnings


def test_empty_file_is_an_empty_scene_with_a_warning() -> None:
    scene = parse_text("// only comments\n\n")
    assert scene.entities == () and "no statements" in scene.warnings[0].message


def test_utf8_bom_is_ignored_with_a_warning() -> None:
    scene = parse_text("\xef\xbb\xbfseed 3")
    assert scene.settings.seed == 3 and "byte-order mark" in scene.warnings[0].message


# -- files --------------------------------------------------------------------------------------


def test_load_reads_any_bytes(tmp_path: Path) -> None:
    path = tmp_path / "s.dsc"
    path.write_bytes(b"// \xe8 \xc3\xa8 \x81\x40\r\nseed 3\r\n")
    assert load(path).settings.seed == 3
    assert load(str(path)).path == str(path)


def test_missing_file(tmp_path: Path) -> None:
    with pytest.raises(TbsimError, match="file not found: .*nope.dsc"):
        load(tmp_path / "nope.dsc")


def test_directory(tmp_path: Path) -> None:
    with pytest.raises(TbsimError, match="is a directory, not a .dsc file"):
        load(tmp_path)


def test_binary_file(tmp_path: Path) -> None:
    path = tmp_path / "b.dsc"
    path.write_bytes(b"GIF89a\x00\x01\x02")
    with pytest.raises(TbsimError, match="binary file"):
        load(path)


def test_unreadable_file(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    path = tmp_path / "u.dsc"
    path.write_text("seed 1")

    def refuse(*args, **kwargs):
        raise PermissionError(13, "Permission denied")

    monkeypatch.setattr("builtins.open", refuse)  # works for root too, unlike chmod 0
    with pytest.raises(TbsimError, match="error trying to load .*u.dsc: Permission denied"):
        load(path)
