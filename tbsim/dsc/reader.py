"""Reading a .dsc file: pass 1, the lark parse (pass 2), and every failure as a TbsimError.

Nothing a user can put in a file gets out of here as anything but :class:`TbsimError`: lark's
errors become "robot: argument 8 (visionclass) must be a number, got word 'robot'" with the
position of the offending token, and any other failure is reported as an error too.
"""

from __future__ import annotations

import gc
import os
import stat
from collections.abc import Iterator
from contextlib import contextmanager

from lark import Token, Tree
from lark.exceptions import LarkError, UnexpectedCharacters, UnexpectedInput, UnexpectedToken

from tbsim.errors import SourcePos, TbsimError

from .builder import SceneBuilder, describe_token
from .directives import ARGUMENTS, KIND_TEXT, argument, describe_argument
from .grammar import DIRECTIVE_OF_TERMINAL, statement_parser
from .model import Scene
from .preprocessor import (
    PreprocessError,
    Preprocessed,
    placeholder_message,
    preprocess,
    warnings_of,
)
from .source import SourceText

_BOMS = ("\ufeff", "\xef\xbb\xbf")  # a decoded and a Latin-1-decoded UTF-8 byte-order mark


def parse_text(
    text: str,
    filename: str = "<string>",
    *,
    strict: bool = False,
    block_comments: bool = False,
    skip_extra_args: bool = False,
) -> Scene:
    """Parse the text of a .dsc file into a :class:`Scene` (errors: :class:`TbsimError`)."""
    try:
        return _parse(text, filename, strict, block_comments, skip_extra_args)
    except TbsimError:
        raise
    except RecursionError as exc:  # pragma: no cover - defensive: nothing here recurses
        raise TbsimError(f"{filename}: cannot read this file ({exc})") from None
    except Exception as exc:  # pragma: no cover - a bug; still never a traceback for the user
        raise TbsimError(f"{filename}: internal error while reading this file: {exc!r}") from exc


def _parse(
    text: str, filename: str, strict: bool, block_comments: bool, skip_extra_args: bool
) -> Scene:
    bom = next((b for b in _BOMS if text.startswith(b)), None)
    if bom:
        text = " " * len(bom) + text[len(bom) :]
    source = SourceText(filename, text)
    try:
        pre = preprocess(source, block_comments=block_comments)
    except PreprocessError as exc:
        raise source.error(exc.message, source.pos(exc.offset)) from None
    if pre.placeholders:
        first = pre.placeholders[0]
        raise source.error(placeholder_message(pre.placeholders), source.pos(first.offset))
    with _collector_paused(len(pre.text) > _LARGE_TEXT):
        tree = _parse_statements(pre, source)
        builder = SceneBuilder(source, pre, skip_extra_args=skip_extra_args)
        if bom:
            builder.warn(
                "UTF-8 byte-order mark ignored (TeamBots reads it as part of the first word)",
                pos=source.pos_at(1, 1),
            )
        builder.warnings.extend(warnings_of(pre, source))
        scene = builder.build(tree, filename)
    if strict and scene.warnings:
        first = scene.warnings[0]
        more = len(scene.warnings) - 1
        extra = f" (and {more} more warning{'s' if more > 1 else ''})" if more else ""
        raise TbsimError(
            f"{first.message}{extra} [--strict turns warnings into errors]",
            first.pos,
            first.source_line,
        )
    return scene


#: Above this many characters the cyclic garbage collector pauses during the parse.
_LARGE_TEXT = 200_000


@contextmanager
def _collector_paused(pause: bool) -> Iterator[None]:
    """Pause Python's cycle collector while a big file's tokens and trees pile up.

    The parse allocates a million acyclic objects for a 100,000-line file, and the collector's
    repeated passes over them made the time per line grow with the file (measured 45 -> 56 us
    per line from 12,500 to 100,000 lines; flat with the collector paused).
    """
    if not pause or not gc.isenabled():
        yield
        return
    gc.disable()
    try:
        yield
    finally:
        gc.enable()


def _parse_statements(pre: Preprocessed, source: SourceText) -> Tree:
    try:
        return statement_parser().parse(pre.text, start="start")
    except UnexpectedToken as exc:
        raise _token_error(exc, pre, source) from None
    except UnexpectedCharacters as exc:
        raise _character_error(exc, pre, source) from None
    except (UnexpectedInput, LarkError) as exc:  # pragma: no cover - other lark failures
        raise TbsimError(f"{source.filename}: cannot parse this file: {exc}") from None


def _pos(pre: Preprocessed, source: SourceText, token: Token):
    if not pre.offsets:
        return source.pos_at(token.line or 1, token.column or 1)
    return source.pos(pre.offsets.source_offset(token.start_pos or 0))


def _token_error(exc: UnexpectedToken, pre: Preprocessed, source: SourceText) -> TbsimError:
    token = exc.token
    stack = getattr(exc.state, "value_stack", None) or []
    keyword = None
    consumed = 0
    for item in reversed(stack):
        if isinstance(item, Token) and item.type in DIRECTIVE_OF_TERMINAL:
            keyword = item
            break
        consumed += 1
    at_end = token.type == "$END"
    if keyword is not None and consumed >= len(ARGUMENTS[DIRECTIVE_OF_TERMINAL[keyword.type]]):
        keyword = None  # the statement is complete; the token is at top level
    if keyword is None:  # punctuation that a macro value or quoted text put at top level
        where = _pos(pre, source, token) if not at_end else None
        return source.error(
            f"unexpected {describe_token(token)} where a directive must start; it comes from a"
            " macro value or quoted text that the preprocessor pasted here"
            " (TeamBots 2.0e: bad format)",
            where,
        )
    directive = DIRECTIVE_OF_TERMINAL[keyword.type]
    which = describe_argument(directive, consumed)
    if at_end:
        return source.error(
            f"{directive}: {which} is missing: the file ends (TeamBots 2.0e: bad format)",
            _pos(pre, source, keyword),
        )
    _, kind = argument(directive, consumed)
    expected = KIND_TEXT.get(kind, "something else")
    message = f"{directive}: {which} must be {expected}, got {describe_token(token)}"
    if token.type in DIRECTIVE_OF_TERMINAL:
        message += f"; is an argument missing? {token.value!r} starts the next statement"
    if token.type == "STRING" and kind == "num":
        message += " (TeamBots 2.0e: bad format)"
    return source.error(message, _pos(pre, source, token))


def _character_error(
    exc: UnexpectedCharacters, pre: Preprocessed, source: SourceText
) -> TbsimError:
    offset = exc.pos_in_stream
    where = source.pos(pre.offsets.source_offset(offset)) if pre.offsets else source.pos(offset)
    char = pre.text[offset] if 0 <= offset < len(pre.text) else ""
    return source.error(
        f"unexpected character {char!r} in the text a macro or quoted value put here"
        " (TeamBots 2.0e: bad format)",
        where,
    )


def load(
    path: str | os.PathLike[str],
    *,
    strict: bool = False,
    block_comments: bool = False,
    skip_extra_args: bool = False,
) -> Scene:
    """Read and parse a .dsc file. Any byte sequence decodes (Latin-1); binary files, files that
    are not regular files (devices, FIFOs) and files over :data:`MAX_FILE_BYTES` are refused."""
    name = os.fspath(path)
    data = read_description(name)
    return parse_text(
        data.decode("latin-1"),
        name,
        strict=strict,
        block_comments=block_comments,
        skip_extra_args=skip_extra_args,
    )


#: The largest .dsc file tbsim reads (bytes; documented in docs/limits.md). The biggest stock or
#: corpus file is far below it; reading time is linear in the size up to here.
MAX_FILE_BYTES = 16 << 20


def read_description(name: str) -> bytes:
    """The bytes of a .dsc file, after the checks that keep reading bounded (see :func:`load`)."""
    try:
        info = os.stat(name)
    except FileNotFoundError:
        raise TbsimError(f"file not found: {name}") from None
    except OSError as exc:
        raise TbsimError(f"error trying to load {name}: {exc.strerror or exc}") from None
    if stat.S_ISDIR(info.st_mode):
        raise TbsimError(f"{name} is a directory, not a .dsc file")
    if not stat.S_ISREG(info.st_mode):
        kind = "a FIFO" if stat.S_ISFIFO(info.st_mode) else (
            "a device" if stat.S_ISCHR(info.st_mode) or stat.S_ISBLK(info.st_mode) else "not a file")
        raise TbsimError(
            f"{name} is {kind}, not a regular file: tbsim reads .dsc descriptions from regular"
            " files only (a FIFO could block and a device could be endless)"
        )
    if info.st_size > MAX_FILE_BYTES:
        raise _too_big(name, info.st_size)
    try:
        with open(name, "rb") as handle:
            data = handle.read(MAX_FILE_BYTES + 1)
    except OSError as exc:
        raise TbsimError(f"error trying to load {name}: {exc.strerror or exc}") from None
    if len(data) > MAX_FILE_BYTES:  # it grew since stat
        raise _too_big(name, len(data))
    nul = data.find(b"\x00")
    if nul >= 0:
        line = data.count(b"\n", 0, nul) + 1
        col = nul - (data.rfind(b"\n", 0, nul) + 1) + 1
        raise TbsimError(
            "a NUL byte: this is a binary file, not a .dsc description", SourcePos(name, line, col)
        )
    return data


def _too_big(name: str, size: int) -> TbsimError:
    return TbsimError(
        f"{name} is {size:,} bytes: tbsim reads .dsc files of at most {MAX_FILE_BYTES:,} bytes"
        " (docs/limits.md)"
    )
