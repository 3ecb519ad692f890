"""Errors and warnings that point at a place in a user's file.

Every problem a user can cause (a bad .dsc, an unknown class, a broken option) is reported as
``FILE:LINE:COL: error: message`` followed by the offending line and a caret, and makes the CLI exit
with status 2. Code that finds such a problem raises :class:`TbsimError` (or a subclass); the CLI is
the only place that turns it into text and an exit status.
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True, slots=True)
class SourcePos:
    """A position in a source file: 1-based line and column."""

    file: str
    line: int
    col: int

    def __str__(self) -> str:
        return f"{self.file}:{self.line}:{self.col}"


def exception_text(exc: BaseException) -> str:
    """``str(exc)`` for a report, even when a plugin's exception cannot be turned into text."""
    try:
        text = str(exc)
    except Exception as inner:  # the report must not fail with the plugin
        return f"<str() of this {type(exc).__name__} raised {type(inner).__name__}>"
    return text if isinstance(text, str) else repr(text)


#: An excerpt longer than this many characters is cut to a window around the column.
EXCERPT_WIDTH = 100


def display_text(text: str) -> str:
    """Text read as Latin-1 (as TeamBots reads bytes) shown as UTF-8 when it is valid UTF-8, so
    that a name written in UTF-8 is not shown as mojibake."""
    if text.isascii():
        return text
    try:
        return text.encode("latin-1").decode("utf-8")
    except (UnicodeEncodeError, UnicodeDecodeError):
        return text


def _excerpt(source_line: str | None, col: int) -> str:
    if source_line is None:
        return ""
    raw = source_line.rstrip("\r\n")
    text = display_text(raw.expandtabs(1))
    at = max(col - 1, 0)
    if text is not raw and not raw.isascii():  # the caret counts the characters shown
        at = len(display_text(raw[:at].expandtabs(1)))
    text = "".join(ch if ch.isprintable() else " " for ch in text)
    if len(text) > EXCERPT_WIDTH:
        start = max(0, min(at - EXCERPT_WIDTH // 2, len(text) - EXCERPT_WIDTH))
        text = ("..." if start else "") + text[start : start + EXCERPT_WIDTH] + (
            "..." if start + EXCERPT_WIDTH < len(text) else "")
        at = at - start + (3 if start else 0)
    return f"\n  {text}\n  {' ' * at}^"


class TbsimError(Exception):
    """A user-facing error. ``exit_status`` is what the CLI exits with (2: bad input)."""

    exit_status = 2

    def __init__(self, message: str, pos: SourcePos | None = None, source_line: str | None = None):
        super().__init__(message)
        self.message = message
        self.pos = pos
        self.source_line = source_line

    def format(self) -> str:
        where = f"{self.pos}: " if self.pos else ""
        col = self.pos.col if self.pos else 0
        return f"{where}error: {display_text(self.message)}{_excerpt(self.source_line, col)}"

    def __str__(self) -> str:
        return self.format()


class OptionError(TbsimError):
    """A bad option value (a ``dictionary`` entry or a ``--set``): ``key`` names the option, so
    the loader can point at the dictionary line or the --set that gave it."""

    def __init__(self, message: str, key: str, pos: SourcePos | None = None,
                 source_line: str | None = None) -> None:
        super().__init__(message, pos, source_line)
        self.key = key


class TbsimErrors(TbsimError):
    """Several independent problems found at once (e.g. every unknown class of a scene), each
    reported at its own position; the exit status is the first one's."""

    def __init__(self, errors: "list[TbsimError]") -> None:
        if not errors:
            raise ValueError("TbsimErrors needs at least one error")
        first = errors[0]
        super().__init__(f"{len(errors)} problems; the first: {first.message}", first.pos, first.source_line)
        self.errors = list(errors)
        self.exit_status = first.exit_status

    def format(self) -> str:
        return "\n".join(e.format() for e in self.errors)


def raise_all(errors: "list[TbsimError]") -> None:
    """Raise nothing, the one error, or all of them together."""
    if len(errors) == 1:
        raise errors[0]
    if errors:
        raise TbsimErrors(errors)


@dataclass(frozen=True, slots=True)
class TbsimWarning:
    """A deviation or oddity worth telling the user about; it never stops a run unless --strict."""

    message: str
    pos: SourcePos | None = None
    source_line: str | None = None

    def format(self) -> str:
        where = f"{self.pos}: " if self.pos else ""
        col = self.pos.col if self.pos else 0
        return f"{where}warning: {display_text(self.message)}{_excerpt(self.source_line, col)}"

    def __str__(self) -> str:
        return self.format()
