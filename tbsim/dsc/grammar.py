"""The lark grammar shipped in this package (``dsc.lark``), and its parser, made once per process.

One grammar serves both passes: the statement parser uses its rules, and pass 1 scans with a
regular expression assembled from the same terminal definitions, so the character classes of
the language are written down in exactly one place.
"""

from __future__ import annotations

import os
import pickle
import re
import sys
from functools import lru_cache
from typing import Any

import lark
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


#: How pass 2 parses: LALR, contextual lexer (a keyword in a class-name slot is a word).
PARSER_OPTIONS: dict[str, Any] = {
    "parser": "lalr",
    "lexer": "contextual",
    "start": ["start", "preprocessor_tokens"],
    "maybe_placeholders": False,
}

#: lark's tables for dsc.lark, written beside it by ``pip install`` (setup.py's build_ext calls
#: :func:`save_parser`); never written at run time, and never committed (.gitignore).
SERIALISED_NAME = "dsc_parser.pickle"


def grammar_text() -> str:
    with open(os.path.join(os.path.dirname(__file__), GRAMMAR_NAME), encoding="utf-8") as fh:
        return fh.read()


def _key(grammar: str) -> tuple[Any, ...]:
    """What the serialised tables were built from: a stale file (an edited grammar, another lark
    or Python) is ignored rather than trusted."""
    return (lark.__version__, sys.version_info[:2], repr(sorted(PARSER_OPTIONS.items())), grammar)


def _build() -> Lark:
    return Lark(grammar_text(), **PARSER_OPTIONS)


def save_parser(path: str) -> None:
    """Build the parser from dsc.lark and write its tables to ``path`` (install time only)."""
    parser = _build()
    with open(path, "wb") as fh:
        pickle.dump(_key(grammar_text()), fh, protocol=pickle.HIGHEST_PROTOCOL)
        parser.save(fh)


def load_serialised(path: str) -> Lark | None:
    """The parser from tables :func:`save_parser` wrote, or None if absent or not for this grammar,
    lark and Python."""
    try:
        with open(path, "rb") as fh:
            if pickle.load(fh) != _key(grammar_text()):
                return None
            return Lark.load(fh)
    except Exception:  # noqa: BLE001 - a damaged file is not trusted: the caller builds afresh
        return None


def serialised_path() -> str:
    return os.path.join(os.path.dirname(__file__), SERIALISED_NAME)


@lru_cache(maxsize=1)
def statement_parser() -> Lark:
    """The pass-2 parser: from the tables written at install time (building them costs ~50 ms a
    run), else built from dsc.lark. ``TBSIM_NO_PARSER_CACHE=1`` always builds it from dsc.lark."""
    if not os.environ.get("TBSIM_NO_PARSER_CACHE"):
        parser = load_serialised(serialised_path())
        if parser is not None:
            return parser
    return _build()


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
