"""Property tests: whatever the text, the reader returns a Scene or raises TbsimError, quickly.

Random texts are built from the language's own pieces (keywords, numbers in every spelling,
quotes, escapes, comment and block-comment markers, punctuation, placeholders, Latin-1 bytes) so
that they reach deep into both passes; corpus files are mutated by deleting, inserting,
duplicating and swapping pieces. The deadline is what "never hangs" means here.
"""

from __future__ import annotations

from datetime import timedelta
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from tbsim.dsc import Scene, parse_text
from tbsim.dsc.grammar import statement_parser
from tbsim.errors import TbsimError

REPO = Path(__file__).parents[2]
CORPUS = REPO.parent / "shared" / "corpus" / "dsc"

statement_parser()  # build lark's tables before the deadlines start

PIECES = [
    "object",
    "linearobject",
    "robot",
    "seed",
    "timeout",
    "TIMESTEP",
    "maxtimestep",
    "trials",
    "bounds",
    "windowsize",
    "background",
    "background_image",
    "graphics",
    "view_icons",
    "view_robot_IDs",
    "vision_noise",
    "time",
    "dictionary",
    "Dictionary",
    "define",
    "DEFINE",
    "logtime",
    "logfilename",
    "westname",
    "eastname",
    "on",
    "off",
    "null",
    "EDU.gatech.cc.is.simulation.GolfBallNoiseSim",
    "AIKHomoG",
    "x009000",
    "X00000",
    "xFFFFFFFFF",
    "0",
    "3",
    "-1.2",
    ".8625",
    "-.",
    ".",
    "5.",
    "1.2.3",
    "10cm",
    "0x00FF00",
    "+9",
    "1e-3",
    "126785987",
    "0.0001",
    "16777215",
    "9" * 40,
    "-" * 3,
    " ",
    " ",
    "\t",
    "\n",
    "\n",
    "\r\n",
    "\r",
    "\x00",
    "\x0c",
    "/",
    "//",
    "/*",
    "*/",
    '"',
    "'",
    "\\",
    "\\\n",
    '"a b"',
    "'q'",
    '"\\101\\n"',
    "$",
    "$name$",
    ",",
    ";",
    "=",
    "#",
    "(",
    ")",
    "*",
    "!",
    "\x7f",
    "\x85",
    "\xe8",
    "\xff",
    "\u4e2d",
]

text_strategy = st.lists(st.one_of(st.sampled_from(PIECES), st.text(max_size=4)), max_size=60).map(
    "".join
)
options_strategy = st.fixed_dictionaries(
    {"strict": st.booleans(), "block_comments": st.booleans(), "skip_extra_args": st.booleans()}
)


def read_or_reject(text: str, **options) -> None:
    try:
        scene = parse_text(text, "prop.dsc", **options)
    except TbsimError as exc:
        # parse_text turns a bug into an "internal error" TbsimError; that must never happen
        assert "internal error" not in exc.message, exc.__cause__
        exc.format()  # the message must render too
        return
    assert isinstance(scene, Scene)
    scene.to_json_dict()
    for warning in scene.warnings:
        warning.format()


@settings(
    max_examples=250,
    deadline=timedelta(milliseconds=500),
    suppress_health_check=[HealthCheck.too_slow],
)
@given(text=text_strategy, options=options_strategy)
def test_random_text_gives_a_scene_or_a_tbsim_error(text: str, options: dict) -> None:
    read_or_reject(text, **options)


@settings(max_examples=60, deadline=timedelta(milliseconds=500))
@given(text=st.text(max_size=300))
def test_arbitrary_unicode_text(text: str) -> None:
    read_or_reject(text)


def _seed_files() -> list[str]:
    names = [
        "oxakromax__SoccerTeamsOriginal/Domains__Roads__kuwait.dsc",
        "oxakromax__SoccerTeamsOriginal/Domains__Network__demo.dsc",
        "Goberas__ISBC_Practica6/robocup.dsc",
        "Goberas__ISBC_Practica6/tempFiles__robocupTemplate.dsc",
        "maymonyu__containment/HIST_35369ae__src__TBSim__containment2.dsc",
        "randazzogae__Robotica_2022/TesinaFinale__Versioni__0_TRY_IT_LEFT_ORIGINALE__TRY_IT_LEFT__Competition.dsc",
        "Goberas__ISBC_Practica6/tournament.dsc",
    ]
    texts = [(REPO / "descriptions" / "robocup.dsc").read_bytes().decode("latin-1")]
    texts += [(CORPUS / n).read_bytes().decode("latin-1") for n in names if (CORPUS / n).exists()]
    return texts


SEED_TEXTS = _seed_files()


@pytest.mark.skipif(not CORPUS.is_dir(), reason="needs ../shared: ../shared/corpus/dsc is absent")
def test_mutation_seeds_are_the_stock_file_and_seven_corpus_files() -> None:
    """Without the corpus the property test below mutates the stock file alone; this says so."""
    assert len(SEED_TEXTS) == 8


@st.composite
def mutated(draw: st.DrawFn) -> str:
    text = draw(st.sampled_from(SEED_TEXTS))
    for _ in range(draw(st.integers(1, 6))):
        size = len(text)
        at = draw(st.integers(0, size))
        span = draw(st.integers(0, 40))
        action = draw(st.sampled_from(["delete", "insert", "duplicate", "swap"]))
        if action == "delete":
            text = text[:at] + text[at + span :]
        elif action == "insert":
            text = text[:at] + draw(st.sampled_from(PIECES)) + text[at:]
        elif action == "duplicate":
            text = text[:at] + text[at : at + span] + text[at:]
        else:
            other = draw(st.integers(0, size))
            a, b = sorted((at, other))
            text = (
                text[:a]
                + text[b : b + span]
                + text[a + span : b]
                + text[a : a + span]
                + text[b + span :]
            )
    return text


@settings(
    max_examples=120,
    deadline=timedelta(milliseconds=800),
    suppress_health_check=[HealthCheck.too_slow],
)
@given(text=mutated(), options=options_strategy)
def test_mutated_corpus_files_give_a_scene_or_a_tbsim_error(text: str, options: dict) -> None:
    read_or_reject(text, **options)


def test_many_chained_and_self_referring_defines_stay_fast() -> None:
    lines = ["define m0 m0"] + [f"define m{i} m{i - 1}" for i in range(1, 2000)]
    lines.append('define loop "loop loop"')
    lines.append("object m1999 0 0 0 0 x0 x0 0 loop")
    scene = parse_text("\n".join(lines))
    assert scene.entities[0].class_name == "m0"
    assert "unknown words 'loop loop'" in scene.warnings[0].message
