"""The lark grammar shipped in this package (``dsc.lark``), built once per process.

One grammar serves both passes: the statement parser uses its rules, and pass 1 scans with a
regular expression assembled from the same terminal definitions, so the character classes of
the language are written down in exactly one place.
"""

from __future__ import annotations

import os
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


def _cache_file() -> str | bool:
    """A private per-user file for lark's parser cache (building the tables costs ~50 ms a run).

    Lark's cache is a pickle checked against a hash of the grammar and options; it is kept in the
    user's own cache directory (mode 0700), never in a shared temporary directory. Set
    ``TBSIM_NO_PARSER_CACHE=1`` to build the parser afresh every time.
    """
    if os.environ.get("TBSIM_NO_PARSER_CACHE"):
        return False
    base = os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache")
    directory = os.path.join(base, "tbsim")
    try:
        os.makedirs(directory, mode=0o700, exist_ok=True)
        if not os.access(directory, os.W_OK) or os.stat(directory).st_uid != os.getuid():
            return False
    except OSError:
        return False
    import lark

    return os.path.join(directory, f"dsc-parser-lark{lark.__version__}.cache")


@lru_cache(maxsize=1)
def statement_parser() -> Lark:
    """The pass-2 parser: LALR, contextual lexer (a keyword in a class-name slot is a word)."""
    options = dict(
        parser="lalr",
        lexer="contextual",
        start=["start", "preprocessor_tokens"],
        maybe_placeholders=False,
    )
    cache = _cache_file()
    if cache:
        try:
            return Lark(grammar_text(), cache=cache, **options)
        except OSError:
            pass
    return Lark(grammar_text(), **options)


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
