"""Pass 1: define macros, dictionary lines, /* */ blocks and $name$ templates (spec §2.4, §2.11)."""

from __future__ import annotations

import pytest

from tbsim.dsc import fill_template, parse_text
from tbsim.errors import TbsimError

OBJ = "object C 0 0 0 0 x0 x0 0"


def test_define_word_value() -> None:
    scene = parse_text(
        "define physics EDU.cmu.cs.coral.abstractrobot.NetNodeSim\nrobot physics DumbNodeGen 0 25 0 x0 x0 2"
    )
    assert scene.robots[0].robot_class == "EDU.cmu.cs.coral.abstractrobot.NetNodeSim"


def test_define_is_case_insensitive_and_names_are_case_sensitive() -> None:
    scene = parse_text("DEFINE t 77\nseed t\nDefine T 5\ntimeout T")
    assert (scene.settings.seed, scene.settings.timeout) == (77, 5)
    with pytest.raises(TbsimError, match="got word 'T'"):
        parse_text("define t 77\nseed T")


def test_quoted_value_is_retokenized_into_several_tokens() -> None:
    scene = parse_text('define us_embassy "0 0"\nobject BinSim us_embassy 0 300 x0000c0 x000000 3')
    e = scene.entities[0]
    assert (e.x, e.y, e.theta, e.radius, e.fg, e.vision_class) == (0.0, 0.0, 0.0, 300.0, 0xC0, 3)


def test_macro_as_a_statement_head() -> None:
    text = (
        'define highway "linearobject EDU.cmu.cs.coral.simulation.HighwaySim"\n'
        'define highway_params "  100    x009000   x000000            2"\n'
        'define frm_a  "-24500 1000"\n'
        'define frm_b  "-23000 800"\n'
        "highway frm_a frm_b highway_params\n"
    )
    scene = parse_text(text)
    wall = scene.entities[0]
    assert wall.class_name == "EDU.cmu.cs.coral.simulation.HighwaySim"
    assert (wall.x1, wall.y1, wall.x2, wall.y2, wall.radius, wall.fg, wall.vision_class) == (
        -24500.0,
        1000.0,
        -23000.0,
        800.0,
        100.0,
        0x009000,
        2,
    )
    # positions inside an expansion point at the macro word that produced them
    assert (wall.pos.line, wall.pos.col) == (5, 1)


def test_column_after_an_expansion_maps_back_to_the_source() -> None:
    scene = parse_text('define A "EDU.some.very.long.ClassName"\nrobot A Ctl 0 0 0 x0 x0 1')
    assert (scene.robots[0].control_pos.line, scene.robots[0].control_pos.col) == (2, 9)


def test_number_value_and_chains() -> None:
    scene = parse_text("define T 1000\ndefine U T\ndefine V U\ntimeout V")
    assert scene.settings.timeout == 1000


def test_later_define_replaces_and_substitution_is_only_after_the_define() -> None:
    scene = parse_text("define s 1\nseed s\ndefine s 2\ntimeout s")
    assert (scene.settings.seed, scene.settings.timeout) == (1, 2)
    with pytest.raises(TbsimError, match="got word 'x'"):
        parse_text("seed x\ndefine x 3")


def test_no_substitution_inside_strings() -> None:
    scene = parse_text('define metro other\nbackground_image "metro"')
    assert scene.settings.background_image == "metro"


def test_keyword_macro_replaces_the_keyword() -> None:
    scene = parse_text("define timeout seed\ntimeout 4")
    assert (scene.settings.seed, scene.settings.timeout) == (4, -1)


def test_self_and_mutual_definitions_never_loop() -> None:
    scene = parse_text(
        "define a a\ndefine b c\ndefine c b\nobject a 0 0 0 0 x0 x0 0 object c 0 0 0 0 x0 x0 0"
    )
    assert [e.class_name for e in scene.entities] == ["a", "c"]  # c was defined as b's value, "c"


def test_expansion_is_not_expanded_again() -> None:
    scene = parse_text('define x y\ndefine z "x"\nobject z 0 0 0 0 x0 x0 0')
    assert scene.entities[0].class_name == "x"


def test_rest_of_a_define_line_is_read_as_usual() -> None:
    scene = parse_text("define a 1 seed a")
    assert scene.settings.seed == 1


def test_define_keeps_line_numbers() -> None:
    scene = parse_text('define a "0 0"\n\n' + OBJ.replace("0 0 0 0", "a 0 0"))
    assert scene.entities[0].pos.line == 3


@pytest.mark.parametrize(
    "text, message",
    [
        ("define", "define: the macro name and value are missing"),
        ("define x", "define x: the value is missing"),
        ("define x // comment\n1", "define x: the value is missing"),
        ("define 3 4", "define: the macro name must be a word, got number 3"),
        ("define , 4", "define: the macro name must be a word, got punctuation ','"),
        (
            "define x ;",
            "define x: the value must be a word, number or quoted text, got punctuation ';'",
        ),
    ],
)
def test_malformed_define(text: str, message: str) -> None:
    with pytest.raises(TbsimError, match=message):
        parse_text(text)


def test_dictionary_value_is_macro_substituted_and_key_is_not() -> None:
    scene = parse_text('define k other\ndefine v "a b"\ndictionary k v 2 "q r"\n')
    assert scene.settings.dictionary_map == {"k": "a b 2.0 q r"}


def test_dictionary_key_may_be_a_keyword_and_the_line_may_carry_a_comment() -> None:
    scene = parse_text("dictionary seed 4 // not a seed\nseed 1\n")
    assert scene.settings.dictionary_map == {"seed": "4.0"}
    assert scene.settings.seed == 1


@pytest.mark.parametrize(
    "text, message",
    [
        ("dictionary\n", "dictionary: the key and value are missing"),
        ("dictionary 3 x\n", "dictionary: the key must be a word, got number 3"),
        ("dictionary k a, b\n", "dictionary k: punctuation ',' in the value"),
        ("dictionary k a", "dictionary k: the file ends without a line end"),
    ],
)
def test_malformed_dictionary(text: str, message: str) -> None:
    with pytest.raises(TbsimError, match=message):
        parse_text(text)


# -- /* ... */ ------------------------------------------------------------------------------------

BLOCK = "seed 1\n/* walls\n" + OBJ + "\n" + OBJ + "\n*/\ntimeout 3\n"


def test_block_comment_content_stays_live_with_a_warning() -> None:
    scene = parse_text(BLOCK)
    assert len(scene.entities) == 2 and scene.settings.timeout == 3
    (warning,) = scene.warnings
    assert warning.pos.line == 2
    assert "lines 3-4 up to the '*/' on line 5 are read as live statements" in warning.message


def test_block_comments_option_comments_them_out() -> None:
    scene = parse_text(BLOCK, block_comments=True)
    assert len(scene.entities) == 0 and scene.settings.timeout == 3
    assert "treated as a block comment up to the */ on line 5" in scene.warnings[0].message


def test_block_comment_markers_inside_comments_and_strings_are_not_blocks() -> None:
    scene = parse_text('// see /* this\nbackground_image "/* x */"\n' + OBJ, block_comments=True)
    assert len(scene.entities) == 1 and not scene.warnings


def test_unterminated_block_comment() -> None:
    scene = parse_text("seed 2 /* open\n" + OBJ, block_comments=True)
    assert scene.settings.seed == 2 and not scene.entities


# -- templates ------------------------------------------------------------------------------------

TEMPLATE = (
    "// $comment$ placeholders in comments do not count\n"
    "maxtimestep $timestep$\n"
    "robot EDU.gatech.cc.is.abstractrobot.SocSmallSim $westrobot$\n"
    "\t-1.2  0    0 x3399ff x444444 1\n"
    "westname $westname$\n"
)


def test_unfilled_placeholder_is_an_error() -> None:
    with pytest.raises(TbsimError) as info:
        parse_text(TEMPLATE)
    err = info.value
    assert err.message.startswith("unfilled template placeholder $timestep$")
    assert "$westrobot$" in err.message and "$comment$" not in err.message
    assert (err.pos.line, err.pos.col) == (2, 13)


def test_fill_template() -> None:
    filled = fill_template(
        TEMPLATE, {"timestep": "50", "westrobot": "AIKHomoG", "westname": "West"}
    )
    scene = parse_text(filled)
    assert scene.settings.timestep == 50
    assert scene.robots[0].control_class == "AIKHomoG"
    assert scene.settings.metadata_map == {"westname": "West"}


def test_fill_template_refuses_missing_values() -> None:
    with pytest.raises(
        TbsimError, match=r"no value for the placeholders \$timestep\$, \$westname\$"
    ):
        fill_template(TEMPLATE, {"westrobot": "AIKHomoG"})
