"""Every directive of spec §2.7: its arguments, their types, the defaults and the Java casts."""

from __future__ import annotations

import json

import pytest

from tbsim.dsc import LinearObjectEntity, ObjectEntity, RobotEntity, Settings, parse_text, rgb
from tbsim.dsc.javanum import java_int, java_long
from tbsim.errors import TbsimError


def settings(text: str) -> Settings:
    return parse_text(text).settings


def test_defaults() -> None:
    s = parse_text("object C 0 0 0 0 x0 x0 0").settings
    assert s == Settings()
    assert s.bounds == (-5.0, 5.0, -5.0, 5.0)
    assert (s.seed, s.timestep, s.timeout, s.trials, s.time) == (-1, 100, -1, -1, 1.0)
    assert s.window_size is None and s.background == 0xFFFFFF and s.graphics is True
    assert not (s.view_robot_trails or s.view_robot_ids or s.view_robot_state)
    assert not (s.view_object_info or s.view_icons)
    assert s.vision_noise == (0.0, 0.0, 31337)
    assert s.dictionary == () and s.dictionary_map == {} and s.background_image is None
    assert s.metadata == ()


def test_object() -> None:
    e = parse_text(
        "object EDU.gatech.cc.is.simulation.ObstacleSim 7 -.8 0 0.33 xC0C0C0 x000000 2"
    ).entities[0]
    assert isinstance(e, ObjectEntity)
    assert (e.class_name, e.x, e.y, e.theta, e.radius) == (
        "EDU.gatech.cc.is.simulation.ObstacleSim",
        7.0,
        -0.8,
        0.0,
        0.33,
    )
    assert (e.fg, e.bg, e.vision_class) == (0xC0C0C0, 0, 2)


def test_linearobject() -> None:
    e = parse_text(
        "linearobject EDU.cmu.cs.coral.simulation.LinearObstacleSim -4 1 5 1 0.2 xC0C0C0 x000000 2"
    ).entities[0]
    assert isinstance(e, LinearObjectEntity)
    assert (e.x1, e.y1, e.x2, e.y2, e.radius, e.fg, e.bg, e.vision_class) == (
        -4.0,
        1.0,
        5.0,
        1.0,
        0.2,
        0xC0C0C0,
        0,
        2,
    )


def test_robot() -> None:
    r = parse_text(
        "robot EDU.gatech.cc.is.abstractrobot.SocSmallSim AIKHomoG -1.2 0 0 xEAEA00 xFFFFFF 1"
    ).robots[0]
    assert isinstance(r, RobotEntity)
    assert (r.robot_class, r.control_class) == (
        "EDU.gatech.cc.is.abstractrobot.SocSmallSim",
        "AIKHomoG",
    )
    assert (r.x, r.y, r.theta, r.fg, r.bg, r.vision_class) == (
        -1.2,
        0.0,
        0.0,
        0xEAEA00,
        0xFFFFFF,
        1,
    )


def test_vision_class_is_truncated_to_int() -> None:
    assert parse_text("object C 0 0 0 0 x0 x0 -1.9").entities[0].vision_class == -1
    assert parse_text("object C 0 0 0 0 x0 x0 3.7").entities[0].vision_class == 3


def test_entities_keep_file_order() -> None:
    text = "robot R A 0 0 0 x0 x0 1\nobject O 0 0 0 0 x0 x0 0\nlinearobject L 0 0 1 1 0 x0 x0 0\nrobot R B 0 0 0 x0 x0 1"
    scene = parse_text(text)
    assert [type(e).__name__ for e in scene.entities] == [
        "RobotEntity",
        "ObjectEntity",
        "LinearObjectEntity",
        "RobotEntity",
    ]
    assert [r.control_class for r in scene.robots] == ["A", "B"]
    assert [type(o).__name__ for o in scene.objects] == ["ObjectEntity", "LinearObjectEntity"]


def test_scalar_directives() -> None:
    s = settings(
        "bounds -1.47 1.47 -.8625 .8625\nseed 3\ntime 1.5\ntimeout 600000\ntimestep 50\n"
        "trials 10\nwindowsize 640 480\nbackground x009000\nvision_noise 0.5 0.1 42\n"
    )
    assert s.bounds == (-1.47, 1.47, -0.8625, 0.8625)
    assert (s.seed, s.time, s.timeout, s.timestep, s.trials) == (3, 1.5, 600000, 50, 10)
    assert s.window_size == (640, 480) and s.background == 0x009000
    assert s.vision_noise == (0.5, 0.1, 42)


def test_integer_settings_are_java_casts() -> None:
    s = settings(
        "seed 3.9 timeout -2.5 timestep 49.99 trials 2.9 windowsize 640.7 -480.2 vision_noise 0 0 7.9"
    )
    assert (s.seed, s.timeout, s.timestep, s.trials, s.window_size, s.vision_noise[2]) == (
        3,
        -2,
        49,
        2,
        (640, -480),
        7,
    )
    assert isinstance(s.seed, int) and isinstance(s.timestep, int)


def test_java_casts_saturate_and_nan_is_zero() -> None:
    assert java_long(1e30) == 2**63 - 1 and java_long(-1e30) == -(2**63)
    assert java_int(3e9) == 2**31 - 1 and java_int(-3e9) == -(2**31)
    assert java_int(float("nan")) == 0 and java_long(float("inf")) == 2**63 - 1
    assert java_int(-0.9) == 0


def test_maxtimestep_is_timestep_and_the_later_one_wins() -> None:
    assert settings("maxtimestep 50").timestep == 50
    assert settings("timestep 20 maxtimestep 50").timestep == 50
    assert settings("maxtimestep 50 timestep 20").timestep == 20


def test_repeated_scalar_directive_last_wins() -> None:
    assert settings("seed 1 seed 2 timeout 5 timeout 6").seed == 2


def test_first_trials_wins() -> None:
    scene = parse_text("trials 3\ntrials 7")
    assert scene.settings.trials == 3
    assert "only the first trials statement counts (line 1)" in scene.warnings[0].message


def test_negative_trials_is_an_error_and_zero_is_fine() -> None:
    with pytest.raises(TbsimError, match="trials: the number of trials must not be negative"):
        parse_text("trials -1")
    assert settings("trials 0").trials == 0
    assert settings("trials -0.5").trials == 0  # (int) -0.5 is 0


def test_zero_or_negative_timestep_is_left_to_the_kernel() -> None:
    assert settings("timestep 0").timestep == 0
    assert settings("timestep -5").timestep == -5


# -- colours --------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    "word, colour",
    [
        ("x009000", 0x009000),
        ("X808080", 0x808080),
        ("Xffffff", 0xFFFFFF),
        ("xFfA0b1", 0xFFA0B1),
        ("X00000", 0x000000),
        ("FF0000", 0xFF0000),
        ("xF", 0x00000F),
        ("x7FFFFFFF", 0xFFFFFF),  # the low 24 bits of the biggest int
        ("x1x2", 0x000102),  # every x is a 0
    ],
)
def test_hex_colour_words(word: str, colour: int) -> None:
    assert settings(f"background {word}").background == colour


def test_decimal_colours() -> None:
    assert settings("background 36864").background == 0x009000
    assert settings("background 255.9").background == 0x0000FF
    assert settings("background -1").background == 0xFFFFFF  # (int) -1, low 24 bits


def test_hex_written_with_a_leading_digit_is_decimal() -> None:
    scene = parse_text("background 009000")
    assert scene.settings.background == 9000
    assert "decimal number" in scene.warnings[0].message


def test_hash_colours() -> None:
    assert settings("background #FF0000").background == 0xFF0000  # '#' is dropped
    assert settings("background #009000").background == 9000


@pytest.mark.parametrize("word", ["red", "xGG0000", "x80000000", "xFFFFFFFFF", "x0_FF"])
def test_bad_colours(word: str) -> None:
    with pytest.raises(
        TbsimError, match=rf"background: argument 1 \(colour\): bad colour '{word}'"
    ):
        parse_text(f"background {word}")


def test_quoted_colour_reads_the_last_number() -> None:
    scene = parse_text('object C 1 2 3 255 "white" x0 0')
    assert scene.entities[0].fg == 255
    assert "last number read before it" in scene.warnings[0].message


def test_rgb_helper() -> None:
    assert rgb(0xEAEA00) == (0xEA, 0xEA, 0x00)
    assert rgb(0x0000FF) == (0, 0, 255)


# -- flags ----------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    "directive, field",
    [
        ("view_robot_trails", "view_robot_trails"),
        ("view_robot_IDs", "view_robot_ids"),
        ("view_robot_state", "view_robot_state"),
        ("view_object_info", "view_object_info"),
        ("view_icons", "view_icons"),
    ],
)
def test_view_flags(directive: str, field: str) -> None:
    assert getattr(settings(f"{directive} on"), field) is True
    assert getattr(settings(f"{directive.upper()} ON"), field) is True
    assert getattr(settings(f"{directive} off"), field) is False
    assert getattr(settings(f'{directive} "on"'), field) is True  # a string's text counts


def test_off_does_not_reset_an_on_flag() -> None:
    assert settings("view_icons on view_icons off").view_icons is True


def test_graphics_flag() -> None:
    assert settings("graphics off").graphics is False
    assert settings("graphics OFF").graphics is False
    assert settings("graphics on").graphics is True


def test_other_flag_words_leave_the_flag_alone() -> None:
    scene = parse_text("view_icons yes")
    assert scene.settings.view_icons is False
    assert "'yes' is neither on nor off" in scene.warnings[0].message


def test_a_number_in_a_flag_slot_is_bad_format() -> None:
    with pytest.raises(TbsimError, match=r"view_icons: argument 1 \(on/off\) must be a word"):
        parse_text("view_icons 1")


# -- dictionary, background_image, UCM ------------------------------------------------------------


def test_dictionary() -> None:
    s = settings('dictionary topology "topo.txt"\ndictionary n 3\ndictionary words a b  c\n')
    assert s.dictionary_map == {"topology": "topo.txt", "n": "3.0", "words": "a b c"}
    assert s.dictionary == (("topology", "topo.txt"), ("n", "3.0"), ("words", "a b c"))


def test_dictionary_numbers_are_java_text_and_a_later_key_replaces() -> None:
    s = settings("dictionary k 10000000 .5\ndictionary k2 x\ndictionary k -0\n")
    assert s.dictionary_map == {"k": "-0.0", "k2": "x"}
    assert settings("dictionary big 10000000 0.0001\n").dictionary_map == {"big": "1.0E7 1.0E-4"}


def test_capitalised_dictionary_stores_only_its_first_token() -> None:
    scene = parse_text("Dictionary k first second\nseed 2")
    assert scene.settings.dictionary_map == {"k": "first"}
    assert scene.settings.seed == 2
    assert "not written in lower case" in scene.warnings[0].message


def test_background_image() -> None:
    assert settings('background_image "metro.jpg"').background_image == "metro.jpg"
    assert settings("background_image metro").background_image == "metro"


def test_ucm_directives_are_metadata_with_warnings() -> None:
    text = (
        'logtime 0\nlogfilename "logfiles;log.xml"\nwestname WestTeam\neastname "East Team"\nseed 3'
    )
    scene = parse_text(text)
    assert scene.settings.metadata_map == {
        "logtime": "0",
        "logfilename": "logfiles;log.xml",
        "westname": "WestTeam",
        "eastname": "East Team",
    }
    assert scene.settings.seed == 3
    lines = [w.pos.line for w in scene.warnings]
    assert lines == [1, 2, 3, 4]
    assert all("UCM tournament fork" in w.message for w in scene.warnings)


def test_json_round_trip() -> None:
    scene = parse_text(
        "seed 3 dictionary a b\nobject C 1 2 3 4 x010203 x0 5\nrobot R S 1 2 3 xFF0000 x0 1\nwestname W\n"
    )
    data = json.loads(json.dumps(scene.to_json_dict()))
    assert data["settings"]["seed"] == 3 and data["settings"]["dictionary"] == {"a": "b"}
    assert data["entities"][0] == {
        "id": 0,
        "kind": "object",
        "class_name": "C",
        "x": 1.0,
        "y": 2.0,
        "theta": 3.0,
        "radius": 4.0,
        "fg": "x010203",
        "bg": "x000000",
        "vision_class": 5,
        "pos": {"file": "<string>", "line": 2, "col": 1},
        "seed": 3,
    }
    assert data["entities"][1]["seed"] == 4 and data["entities"][1]["control_seed"] == 5
    assert data["warnings"][0]["pos"]["line"] == 4


def test_settings_positions() -> None:
    scene = parse_text("\nseed 3\n  timestep 50\nmaxtimestep 20")
    assert scene.settings_pos("seed").line == 2
    assert scene.settings_pos("timestep").line == 4
    assert scene.settings_pos("timeout") is None


def test_seeds_follow_the_seed_statement_where_it_stands() -> None:
    scene = parse_text(
        "object A 0 0 0 0 x0 x0 0\nseed 10\nrobot R C 0 0 0 x0 x0 1\nobject B 0 0 0 0 x0 x0 0"
    )
    assert scene.entity_seeds() == ((-1, None), (10, 11), (12, None))
    assert "seed after 1 entities" in scene.warnings[0].message
