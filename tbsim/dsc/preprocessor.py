"""Pass 1 of TeamBots' reader: the preprocessor (``EDU.cmu.cs.coral.util.PreProcessor``, §2.4).

It tokenizes the whole file with line ends as tokens and writes a text for pass 2: ``define``
statements vanish and later words that name a macro become its value; a ``dictionary`` line
becomes ``dictionary KEY "rest of the line"``; punctuation and single-quoted text vanish; every
line end stays. Like the original, the output is text that pass 2 tokenizes again, so a macro
value is re-read as several tokens (``define us_embassy "0 0"``) or even a statement head.

Two things differ from the original, on purpose and without changing any token pass 2 reads:
numbers keep their written text (pass 2 computes TeamBots' value from it, see
:mod:`tbsim.dsc.javanum`; that is how tbsim reads scientific-notation-corrupted numbers as
written), and dropped tokens become blanks rather than disappearing, so columns survive.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field

from tbsim.errors import TbsimWarning

from .grammar import pass1_token_pattern, word_pattern
from .javanum import accumulate, java_double_text
from .source import OffsetMap, SourceText

_ESCAPES = {"a": "\x07", "b": "\b", "f": "\f", "n": "\n", "r": "\r", "t": "\t", "v": "\x0b"}

#: The characters that StreamTokenizer makes one-character tokens (the grammar's ORDINARY,
#: without its rule for a '-' that no digit or '.' follows).
ORDINARY_CHARS = "!#$%&()*+,:;<=>?@`{|}~\x7f-\x9f"

# A run of one-character punctuation tokens other than '$' (which may start a placeholder): pass 1
# drops each of them, so a run is blanked in one edit (a 1 MB line of punctuation stays linear).
_ORDINARY_RUN = re.compile(r"(?:[!#%&()*+,:;<=>?@`{|}~\x7f-\x9f]|-(?![0-9.]))+")

#: The most characters macro expansion may add to a file's text (documented in docs/limits.md):
#: each use of a macro pastes its value, so a long value used many times would otherwise grow
#: the text (and pass 2's time and memory) as the product of the two.
MAX_EXPANSION_GROWTH = 1 << 20

# Files that mention none of these are handled line by line (the fast path below).
_NEEDS_FULL_SCAN = re.compile(r"(?i:define)|dictionary|/\*")
# A line whose live part (before any '/') holds a quote or a token pass 1 drops. Conservative:
# a flagged line is scanned token by token, an unflagged one is copied as it is.
_FLAGGED_LINE = re.compile(
    rf"^(?:[^\n/\"'{ORDINARY_CHARS}\-]|-(?=[0-9.]))*+(?:[\"'{ORDINARY_CHARS}]|-(?![0-9.]))",
    re.MULTILINE,
)


def string_value(token: str) -> str:
    """The contents of a quoted token, with StreamTokenizer's escapes (spec §2.3)."""
    quote = token[0]
    out: list[str] = []
    i, n = 1, len(token)
    while i < n:
        ch = token[i]
        if ch == quote:
            break
        i += 1
        if ch != "\\":
            out.append(ch)
            continue
        if i >= n:  # a backslash at the very end: Java stores (char) -1
            out.append("\uffff")
            break
        first = token[i]
        i += 1
        if "0" <= first <= "7":
            value = ord(first) - 48
            if i < n and "0" <= token[i] <= "7":
                value = value * 8 + ord(token[i]) - 48
                i += 1
                if i < n and "0" <= token[i] <= "7" and first <= "3":
                    value = value * 8 + ord(token[i]) - 48
                    i += 1
            out.append(chr(value))
        else:
            out.append(_ESCAPES.get(first, first))
    return "".join(out)


def _blank(segment: str) -> str:
    """Spaces in place of a dropped token, keeping its line ends."""
    if "\n" not in segment:
        return " " * len(segment)
    return "".join("\n" if ch == "\n" else " " for ch in segment)


@dataclass(frozen=True)
class Placeholder:
    """A ``$name$`` template placeholder in live text (its offset is the first ``$``)."""

    name: str
    offset: int


@dataclass
class Preprocessed:
    """Pass 1's output text, how it maps back to the source, and what pass 1 noticed."""

    text: str
    offsets: OffsetMap
    placeholders: list[Placeholder] = field(default_factory=list)
    warnings: list[tuple[int, str]] = field(default_factory=list)  # (source offset, message)


class PreprocessError(Exception):
    """A malformed define or dictionary (the original crashes): message and source offset."""

    def __init__(self, message: str, offset: int) -> None:
        super().__init__(message)
        self.message = message
        self.offset = offset


class _Pass1:
    def __init__(self, source: SourceText, block_comments: bool) -> None:
        self.source = source
        self.text = source.text
        self.block_comments = block_comments
        self.match = pass1_token_pattern().match
        self.edits: list[tuple[int, int, str]] = []
        self.macros: dict[str, str] = {}
        self.placeholders: list[Placeholder] = []
        self.warnings: list[tuple[int, str]] = []
        self.growth = 0  # characters macro expansion added so far
        self._placeholder = re.compile(r"\$(" + word_pattern().pattern + r")\$")

    # -- scanning -------------------------------------------------------------------------------

    def token(self, pos: int) -> tuple[str, int]:
        """Kind and end of the token at ``pos`` (every character starts some token)."""
        m = self.match(self.text, pos)
        if m is None:  # cannot happen: ORDINARY takes any character the others do not
            return "ORDINARY", pos + 1
        return m.lastgroup or "ORDINARY", m.end()

    def next_token(self, pos: int) -> tuple[str, int, int]:
        """The next token on from ``pos`` that is not a blank or comment: (kind, start, end)."""
        n = len(self.text)
        while pos < n:
            kind, end = self.token(pos)
            if kind not in ("BLANK", "COMMENT"):
                return kind, pos, end
            pos = end
        return "EOF", n, n

    def scan(self, pos: int, stop_at_line_end: bool) -> int:
        text, n, edits = self.text, len(self.text), self.edits
        match = self.match
        macros = self.macros
        while pos < n:
            m = match(text, pos)
            kind = m.lastgroup if m is not None else "ORDINARY"
            end = m.end() if m is not None else pos + 1
            if kind == "WORD":
                word = m.group()  # type: ignore[union-attr]
                if len(word) == 6 and word.lower() == "define":
                    end = self.define(pos, end)
                elif word == "dictionary":
                    end = self.dictionary(pos, end)
                elif macros and word in macros:
                    value = macros[word]
                    self.growth += len(value) + 1 - len(word)
                    if self.growth > MAX_EXPANSION_GROWTH:
                        self.too_much_expansion(word, pos)
                    edits.append((pos, end, value + " "))
            elif kind == "NEWLINE":
                if stop_at_line_end:
                    return end
            elif kind == "STRING":
                if "\\" in text[pos:end]:
                    edits.append((pos, end, '"' + string_value(text[pos:end]) + '"'))
            elif kind == "SQ_STRING":
                edits.append((pos, end, _blank(text[pos:end])))
            elif kind == "ORDINARY":
                if text[pos] == "$":
                    self.ordinary(pos)
                else:
                    end = _ORDINARY_RUN.match(text, pos).end()  # type: ignore[union-attr]
                    edits.append((pos, end, " " * (end - pos)))
            elif kind == "COMMENT" and text.startswith("/*", pos):
                end = self.block_comment(pos, end)
            pos = end
        return pos

    def ordinary(self, pos: int) -> None:
        if self.text[pos] == "$":
            m = self._placeholder.match(self.text, pos)
            if m:
                self.placeholders.append(Placeholder(m.group(1), pos))
        self.edits.append((pos, pos + 1, " "))

    # -- define and dictionary ------------------------------------------------------------------

    def _describe(self, kind: str, start: int, end: int) -> str:
        if kind in ("NEWLINE", "EOF"):
            return "the end of the line" if kind == "NEWLINE" else "the end of the file"
        token = self.text[start:end]
        if kind == "NUMBER":
            return f"number {token}"
        return f"{'punctuation' if kind == 'ORDINARY' else 'quoted text'} {token!r}"

    def define(self, start: int, pos: int) -> int:
        """``define NAME VALUE``: both on the define line; emits nothing (spec §2.4.1)."""
        text = self.text
        kind, n_start, n_end = self.next_token(pos)
        if kind == "WORD":
            name = text[n_start:n_end]
        elif kind in ("STRING", "SQ_STRING"):
            name = string_value(text[n_start:n_end])
        elif kind in ("NEWLINE", "EOF"):
            raise PreprocessError("define: the macro name and value are missing", start)
        else:
            self._placeholder_in(n_start)
            raise PreprocessError(
                f"define: the macro name must be a word, got {self._describe(kind, n_start, n_end)}"
                " (TeamBots 2.0e crashes here)",
                n_start,
            )
        kind, v_start, v_end = self.next_token(n_end)
        if kind == "WORD":
            word = text[v_start:v_end]
            value = self.macros.get(word, word)  # a defined name stores its value: chains resolve
        elif kind == "NUMBER":
            value = text[v_start:v_end]  # as written; pass 2 computes TeamBots' value from it
        elif kind in ("STRING", "SQ_STRING"):
            value = string_value(text[v_start:v_end])
        elif kind in ("NEWLINE", "EOF"):
            raise PreprocessError(
                f"define {name}: the value is missing; it must be on the define line"
                " (TeamBots 2.0e would take the line end as the value and miscount later lines)",
                n_start,
            )
        else:
            self._placeholder_in(v_start)
            raise PreprocessError(
                f"define {name}: the value must be a word, number or quoted text, got"
                f" {self._describe(kind, v_start, v_end)} (TeamBots 2.0e crashes here)",
                v_start,
            )
        self.macros[name] = value
        self.edits.append((start, v_end, _blank(text[start:v_end])))
        return v_end

    def dictionary(self, start: int, pos: int) -> int:
        """``dictionary KEY rest of line`` becomes ``dictionary KEY "rest joined"`` (§2.4.2)."""
        text = self.text
        kind, k_start, k_end = self.next_token(pos)
        if kind in ("NEWLINE", "EOF"):
            raise PreprocessError("dictionary: the key and value are missing", start)
        if kind != "WORD":
            self._placeholder_in(k_start)
            raise PreprocessError(
                f"dictionary: the key must be a word, got {self._describe(kind, k_start, k_end)}"
                + (
                    " (TeamBots 2.0e would store the value under 'null')"
                    if kind == "NUMBER"
                    else ""
                ),
                k_start,
            )
        key = text[k_start:k_end]
        values: list[str] = []
        at = k_end
        while True:
            kind, t_start, t_end = self.next_token(at)
            if kind == "NEWLINE":
                break
            if kind == "EOF":
                raise PreprocessError(
                    f"dictionary {key}: the file ends without a line end after this line"
                    " (TeamBots 2.0e crashes here); add a line end",
                    start,
                )
            token = text[t_start:t_end]
            if kind == "WORD":
                value = self.macros.get(token, token)
                if value is not token:
                    self.growth += len(value) - len(token)
                    if self.growth > MAX_EXPANSION_GROWTH:
                        self.too_much_expansion(token, t_start)
                values.append(value)
            elif kind == "NUMBER":
                values.append(java_double_text(accumulate(token)))
            elif kind in ("STRING", "SQ_STRING"):
                values.append(string_value(token))
            else:
                self._placeholder_in(t_start)
                raise PreprocessError(
                    f"dictionary {key}: punctuation {token!r} in the value"
                    " (TeamBots 2.0e crashes here); put the value in double quotes",
                    t_start,
                )
            at = t_end
        self.edits.append((start, t_start, f'dictionary {key} "{" ".join(values)}"'))
        return t_start

    def too_much_expansion(self, word: str, pos: int) -> None:
        raise PreprocessError(
            f"macro expansion would make the text more than {MAX_EXPANSION_GROWTH:,} characters"
            f" longer (here, at a use of {word!r}); tbsim's limit on expansion (docs/limits.md)"
            " keeps reading time linear in the file's size",
            pos,
        )

    def _placeholder_in(self, pos: int) -> None:
        """A template placeholder where define/dictionary wanted a token: report that instead."""
        m = self._placeholder.match(self.text, pos)
        if m:
            raise PreprocessError(placeholder_message([Placeholder(m.group(1), pos)]), pos)

    # -- /* ... */ ------------------------------------------------------------------------------

    def block_comment(self, pos: int, end: int) -> int:
        """``/*`` is not a block comment in TeamBots: only the rest of its line is (spec §2.11)."""
        text = self.text
        close = text.find("*/", pos + 2)
        open_line = self.source.linecol(pos)[0]
        close_line = self.source.linecol(close)[0] if close >= 0 else None
        if self.block_comments:
            stop = len(text) if close < 0 else close + 2
            self.edits.append((pos, stop, _blank(text[pos:stop])))
            closing = f"the */ on line {close_line}" if close_line else "the end of the file"
            self.warnings.append(
                (
                    pos,
                    f"'/*' treated as a block comment up to {closing} (block_comments);"
                    " TeamBots 2.0e comments out only the rest of this line"
                    " and reads the lines inside as live statements",
                )
            )
            return stop
        if close_line is None:
            inside = "no '*/' follows, and every later line is read as usual"
        elif close_line > open_line + 1:
            inside = (
                f"lines {open_line + 1}-{close_line - 1} up to the '*/' on line {close_line}"
                " are read as live statements"
            )
        else:
            inside = "the '*/' that closes it is dropped"
        self.warnings.append(
            (
                pos,
                "'/*' does not start a block comment in TeamBots 2.0e: only the rest of this line"
                f" is a comment, and {inside}; block_comments (--block-comments) comments them out",
            )
        )
        return end

    # -- output ---------------------------------------------------------------------------------

    def run(self) -> Preprocessed:
        text = self.text
        if _NEEDS_FULL_SCAN.search(text):
            self.scan(0, stop_at_line_end=False)
        else:
            pos = 0
            search = _FLAGGED_LINE.search
            while True:
                m = search(text, pos)
                if m is None:
                    break
                pos = self.scan(m.start(), stop_at_line_end=True)
        return self.assemble()

    def assemble(self) -> Preprocessed:
        text = self.text
        if not self.edits:
            return Preprocessed(text, OffsetMap([]), self.placeholders, self.warnings)
        pieces: list[str] = []
        moves: list[tuple[int, int, int, int]] = []
        last = out = 0
        for start, end, replacement in self.edits:
            pieces.append(text[last:start])
            out += start - last
            original = text[start:end]
            if len(replacement) != len(original) or (
                ("\n" in replacement or "\n" in original)
                and _blank(replacement) != _blank(original)
            ):
                moves.append((out, out + len(replacement), start, end))
            pieces.append(replacement)
            out += len(replacement)
            last = end
        pieces.append(text[last:])
        return Preprocessed("".join(pieces), OffsetMap(moves), self.placeholders, self.warnings)


def preprocess(source: SourceText, *, block_comments: bool = False) -> Preprocessed:
    """Run pass 1 over a source text; :class:`PreprocessError` for a malformed define/dictionary."""
    return _Pass1(source, block_comments).run()


def find_placeholders(text: str) -> list[Placeholder]:
    """The ``$name$`` placeholders in the live text of ``text`` (not in comments or strings)."""
    pass1 = _Pass1(SourceText("<template>", text), block_comments=False)
    try:
        pass1.run()
    except PreprocessError:  # a malformed define: the placeholders found before it
        pass
    return pass1.placeholders


def placeholder_message(placeholders: list[Placeholder]) -> str:
    names = list(dict.fromkeys(f"${p.name}$" for p in placeholders))
    first = names[0]
    more = f" ({len(names)} placeholders: {', '.join(names)})" if len(names) > 1 else ""
    return (
        f"unfilled template placeholder {first}{more}: this file is a template; fill it first"
        " (tbsim.dsc.fill_template)"
    )


def warnings_of(pre: Preprocessed, source: SourceText) -> list[TbsimWarning]:
    return [source.warning(message, source.pos(offset)) for offset, message in pre.warnings]
