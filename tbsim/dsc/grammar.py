"""The lark grammar shipped in this package (``dsc.lark``), built once per process.

One grammar serves both passes: the statement parser uses its rules, and pass 1 scans with a
regular expression assembled from the same terminal definitions, so the character classes of
the language are written down in exactly one place.
"""

from __future__ import annotations

import re
from functools import lru_cache
from importlib import resources

from lark import Lark

GRAMMAR_NAME = "dsc.lark"

#: Keyword terminal -> directive name, as messages spell it.
DIRECTIVE_OF_TERMINAL = {
    "OBJECT": "object",
    "LINEAROBJECT": "linearobject",
    "ROBOT": "robot",
    "BOUNDS": "bounds",
    "SEED": "seed",
    "TIME": "time",
    "TIMEOUT": "timeout",
    "TIMESTEP": "timestep",
    "MAXTIMESTEP": "maxtimestep",
    "TRIALS": "trials",
    "WINDOWSIZE": "windowsize",
    "BACKGROUND": "background",
    "BACKGROUND_IMAGE": "background_image",
    "GRAPHICS": "graphics",
    "VIEW_ROBOT_TRAILS": "view_robot_trails",
    "VIEW_ROBOT_IDS": "view_robot_IDs",
    "VIEW_ROBOT_STATE": "view_robot_state",
    "VIEW_OBJECT_INFO": "view_object_info",
    "VIEW_ICONS": "view_icons",
    "VISION_NOISE": "vision_noise",
    "DICTIONARY": "dictionary",
    "LOGTIME": "logtime",
    "LOGFILENAME": "logfilename",
    "WESTNAME": "westname",
    "EASTNAME": "eastname",
}

#: Pass 1's token kinds, most frequent first (their first characters never overlap).
PASS1_TERMINALS = (
    "BLANK",
    "WORD",
    "NUMBER",
    "NEWLINE",
    "COMMENT",
    "STRING",
    "SQ_STRING",
    "ORDINARY",
)


def grammar_text() -> str:
    return resources.files(__package__).joinpath(GRAMMAR_NAME).read_text(encoding="utf-8")


@lru_cache(maxsize=1)
def statement_parser() -> Lark:
    """The pass-2 parser: LALR, contextual lexer (a keyword in a class-name slot is a word)."""
    return Lark(
        grammar_text(),
        parser="lalr",
        lexer="contextual",
        start=["start", "preprocessor_tokens"],
        maybe_placeholders=False,
    )


@lru_cache(maxsize=1)
def pass1_token_pattern() -> re.Pattern[str]:
    """One alternation of the grammar's terminals, with a named group per token kind."""
    parser = statement_parser()
    parts = [
        f"(?P<{name}>{parser.get_terminal(name).pattern.to_regexp()})" for name in PASS1_TERMINALS
    ]
    return re.compile("|".join(parts))


@lru_cache(maxsize=1)
def word_pattern() -> re.Pattern[str]:
    return re.compile(statement_parser().get_terminal("WORD").pattern.to_regexp())
