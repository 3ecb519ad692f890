"""The tokenizer rules of spec §2.2-§2.3, checked through what a statement ends up holding."""

from __future__ import annotations

import pytest

from tbsim.dsc import parse_text
from tbsim.dsc.javanum import accumulate, java_double_text, read_number
from tbsim.errors import TbsimError


def obj(args: str, cls: str = "C"):
    """The single object of ``object C <args>``."""
    scene = parse_text(f"object {cls} {args}")
    assert len(scene.entities) == 1
    return scene.entities[0]


def bounds(text: str) -> tuple[float, ...]:
    return parse_text(f"bounds {text}").settings.bounds


# -- numbers ------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    "text, value",
    [
        (".8625", 0.8625),
        ("-.8", -0.8),
        ("5.", 5.0),
        ("-.15", -0.15),
        ("1000", 1000.0),
        ("0.02", 0.02),
        ("-1.2", -1.2),
    ],
)
def test_number_spellings(text: str, value: float) -> None:
    assert bounds(f"{text} 0 0 0")[0] == value


def test_lone_dot_is_zero_and_minus_dot_is_negative_zero() -> None:
    left, right, _, _ = bounds(". -. 1 2")
    assert left == 0.0 and right == 0.0
    assert str(right) == "-0.0"


def test_second_dot_starts_a_new_number() -> None:
    assert bounds("1.2.3 4 5") == (1.2, 0.3, 4.0, 5.0)


def test_letters_end_a_number_and_start_a_word() -> None:
    # 10cm is 10 then the word cm, which lands in the next slot
    with pytest.raises(
        TbsimError, match=r"bounds: argument 2 \(right\) must be a number, got word 'cm'"
    ):
        parse_text("bounds 10cm 1 2 3")


def test_no_exponent_syntax() -> None:
    # 1e-3 is 1 then the word e-3 (a word may contain '-')
    with pytest.raises(TbsimError, match="got word 'e-3'"):
        parse_text("bounds 1e-3 1 2 3")


def test_hex_with_0x_prefix_is_zero_then_a_word() -> None:
    # object C x y theta r colour colour vc: 0x00FF00 fills fg with 0 and bg with x00FF00
    entity = obj("1 2 3 4 0x00FF00 5")
    assert (entity.fg, entity.bg, entity.vision_class) == (0, 0x00FF00, 5)


def test_plus_sign_is_dropped() -> None:
    assert bounds("+9 +.5 1 2")[:2] == (9.0, 0.5)


def test_minus_alone_is_dropped_punctuation() -> None:
    assert bounds("- 1 2 3 4") == (1.0, 2.0, 3.0, 4.0)
    assert bounds("--5 1 2 3") == (-5.0, 1.0, 2.0, 3.0)


def test_accumulate_then_divide_is_not_a_decimal_parser() -> None:
    # 17 digits: StreamTokenizer's sum rounds on the way; the result may differ from float()
    text = "54.07152330911474"
    v = 0.0
    for ch in text.replace(".", ""):
        v = v * 10 + int(ch)
    expected_first = v / 1e14
    assert accumulate(text) == expected_first
    # tbsim's value is TeamBots': re-printed by Double.toString and accumulated again
    assert read_number(text).value == accumulate(java_double_text(expected_first))


def test_accumulate_powers_of_ten_by_repeated_multiplication() -> None:
    text = "0." + "0" * 22 + "7"  # 23 digits after the point: 10^23 is not a double
    denom = 10.0
    for _ in range(22):
        denom *= 10.0
    assert accumulate(text) == 7.0 / denom == 7.000000000000001e-23
    assert float(text) == 7e-23  # a correctly rounded parser gives a different double


@pytest.mark.parametrize(
    "value, text",
    [
        (0.0, "0.0"),
        (-0.0, "-0.0"),
        (3.0, "3.0"),
        (-0.5, "-0.5"),
        (0.8625, "0.8625"),
        (1000.0, "1000.0"),
        (9999999.0, "9999999.0"),
        (0.001, "0.001"),
        (1e7, "1.0E7"),
        (126785987.0, "1.26785987E8"),
        (1e-4, "1.0E-4"),
        (9.9e-4, "9.9E-4"),
        (16777215.0, "1.6777215E7"),
        (-2.5e-5, "-2.5E-5"),
        (float("inf"), "Infinity"),
    ],
)
def test_java_double_text(value: float, text: str) -> None:
    assert java_double_text(value) == text


def test_huge_digit_strings_are_refused_not_read_as_infinity() -> None:
    # TeamBots writes such a number as the word Infinity and rejects the file (issue 18: an
    # infinite coordinate used to be accepted with a warning, and a ball at +inf scored at t = 0)
    with pytest.raises(TbsimError, match=r"argument 1 \(left\) 9{400} is too large.*Infinity") as info:
        parse_text("bounds " + "9" * 400 + " ." + "9" * 400 + " 1 2")
    assert (info.value.pos.line, info.value.pos.col) == (1, 8)


# -- words --------------------------------------------------------------------------------------


def test_word_characters() -> None:
    scene = parse_text(
        "robot EDU.gatech.cc.is.abstractrobot.SocSmallSim t111209.equipos.Test_Player[x]^\\ 0 0 0 x0 x0 1"
    )
    robot = scene.robots[0]
    assert robot.robot_class == "EDU.gatech.cc.is.abstractrobot.SocSmallSim"
    assert robot.control_class == "t111209.equipos.Test_Player[x]^\\"


def test_latin1_bytes_are_word_characters() -> None:
    scene = parse_text("object Caf\xe9.Sim\xff 0 0 0 0 x0 x0 0")
    assert scene.entities[0].class_name == "Caf\xe9.Sim\xff"


def test_c1_control_bytes_are_dropped_punctuation() -> None:
    scene = parse_text("object C\x85 0 0 0 0 x0 x0 0")
    assert scene.entities[0].class_name == "C"


def test_keywords_are_case_insensitive() -> None:
    scene = parse_text("TIMEOUT 5 Background x00FF00 SeEd 7 OBJECT C 0 0 0 0 x0 x0 0")
    s = scene.settings
    assert (s.timeout, s.background, s.seed, len(scene.entities)) == (5, 0x00FF00, 7, 1)


def test_keyword_inside_a_longer_word_is_not_a_keyword() -> None:
    scene = parse_text("seeds objects\nseed 3")
    assert scene.settings.seed == 3 and not scene.entities
    assert "unknown words 'seeds objects' ignored" in scene.warnings[0].message


def test_keyword_spelled_word_in_a_class_slot_is_a_class_name() -> None:
    scene = parse_text("object robot 1 2 3 4 x0 x0 0 robot seed timeout 0 0 0 x0 x0 1")
    assert scene.entities[0].class_name == "robot"
    assert (scene.robots[0].robot_class, scene.robots[0].control_class) == ("seed", "timeout")


def test_class_names_keep_their_case() -> None:
    assert obj("0 0 0 0 x0 x0 0", cls="Edu.Some.CLASS").class_name == "Edu.Some.CLASS"


# -- comments, strings, punctuation ---------------------------------------------------------------


def test_slash_comments_to_end_of_line() -> None:
    scene = parse_text("seed 3 / a single slash is enough\ntimeout 9 // two work too\n// seed 8")
    assert (scene.settings.seed, scene.settings.timeout) == (3, 9)


def test_slash_in_an_unquoted_path_comments_out_the_rest() -> None:
    scene = parse_text("background_image images/field.gif seed 5\nseed 2")
    assert scene.settings.background_image == "images"
    assert scene.settings.seed == 2


def test_double_quoted_string_keeps_a_slash() -> None:
    scene = parse_text('background_image "images/field.gif" seed 5')
    assert scene.settings.background_image == "images/field.gif"
    assert scene.settings.seed == 5


def test_single_quoted_text_vanishes() -> None:
    scene = parse_text("seed 'not a seed' 3 timeout 'x' 4")
    assert (scene.settings.seed, scene.settings.timeout) == (3, 4)


def test_string_escapes() -> None:
    scene = parse_text(r'background_image "a\tb\101\7\q"')
    assert scene.settings.background_image == "a\tbA\x07q"


def test_strings_are_decoded_twice_as_in_the_two_passes() -> None:
    # pass 1 turns \\ into \ and writes "...\" ; pass 2 reads \" as an escaped quote, so the
    # string runs on to the end of the line and swallows `seed 1`
    scene = parse_text('background_image "q\\\\" seed 1\ntimeout 2')
    assert scene.settings.background_image == 'q" seed 1'
    assert (scene.settings.seed, scene.settings.timeout) == (-1, 2)


def test_unclosed_string_ends_at_the_line_end() -> None:
    scene = parse_text('background_image "metro.jpg\nseed 4')
    assert scene.settings.background_image == "metro.jpg"
    assert scene.settings.seed == 4


def test_punctuation_vanishes() -> None:
    assert bounds("-1.47, 1.47, -.8625, .8625;") == (-1.47, 1.47, -0.8625, 0.8625)
    scene = parse_text("=======\n(seed) = 3 ! # % & * ? @ ` { | } ~ <>:")
    assert scene.settings.seed == 3


# -- layout ---------------------------------------------------------------------------------------


def test_statements_span_lines_with_comment_lines_inside() -> None:
    text = (
        "robot EDU.gatech.cc.is.abstractrobot.SocSmallSim deme.Demeleblond\n"
        "//---- your control system name goes here ^^^^\n"
        "\t-1.2 0 0 x1E88E5 xFFFFFF 1\n"
    )
    robot = parse_text(text).robots[0]
    assert (robot.control_class, robot.x, robot.fg, robot.vision_class) == (
        "deme.Demeleblond",
        -1.2,
        0x1E88E5,
        1,
    )
    assert (robot.pos.line, robot.pos.col) == (1, 1)
    assert (robot.control_pos.line, robot.control_pos.col) == (1, 50)


@pytest.mark.parametrize("eol", ["\n", "\r\n", "\r"])
def test_line_endings(eol: str) -> None:
    text = eol.join(["// c", "seed 3", "", "object C 1 2 3 4", "  x0 x0 0", "timeout 5"])
    scene = parse_text(text)
    assert scene.settings.seed == 3 and scene.settings.timeout == 5
    assert scene.entities[0].pos.line == 4


def test_no_final_newline_and_tabs_and_nul_whitespace() -> None:
    scene = parse_text("seed\t3\x00timeout\x0c 7")
    assert (scene.settings.seed, scene.settings.timeout) == (3, 7)


def test_non_ascii_bytes_in_comments() -> None:
    utf8 = "// è più già: ñandú\n".encode("utf-8").decode("latin-1")
    gbk = "// 机器人足球\n".encode("gbk").decode("latin-1")
    scene = parse_text(utf8 + gbk + "seed 3")
    assert scene.settings.seed == 3


def test_positions_are_of_the_statement_keyword() -> None:
    scene = parse_text("\n\n   object C\n 1 2 3 4 x0 x0 0")
    assert (scene.entities[0].pos.line, scene.entities[0].pos.col) == (3, 4)


def _spec_class(ch: str) -> str:
    """The character classes of spec §2.2, written out independently of the grammar."""
    code = ord(ch)
    if code <= 0x20:
        return "blank"
    if ch == "/":
        return "comment"
    if ch == '"':
        return "string"
    if ch == "'":
        return "sq_string"
    if ch in "0123456789.":
        return "number"
    if "a" <= ch <= "z" or 0x41 <= code <= 0x5F or code >= 0xA0:
        return "word"
    return "ordinary"  # ! # $ % & ( ) * + , : ; < = > ? @ ` { | } ~ DEL 0x80-0x9F, and a lone -


def test_character_classes_of_the_grammar_match_the_spec() -> None:
    from tbsim.dsc.grammar import pass1_token_pattern

    pattern = pass1_token_pattern()
    samples = [*range(0x3000), 0x212A, 0x17F, 0x131, 0xFEFF, 0x10FFFF]
    for code in samples:
        ch = chr(code)
        m = pattern.match(ch)
        kind = m.lastgroup.lower().replace("newline", "blank") if m and m.end() == 1 else None
        assert kind == _spec_class(ch), hex(code)
        if kind == "word" or ch in "0123456789.-":  # continues a word
            m = pattern.match("a" + ch)
            assert (m.lastgroup, m.end()) == ("WORD", 2), hex(code)
