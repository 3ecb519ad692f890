"""A .dsc text and the positions in it that messages point at.

Line ends are normalised to ``\\n`` first (CR LF and a lone CR are one line end each, as in
StreamTokenizer), so offsets, lines and columns all refer to that normalised text; columns are
unchanged by the normalisation. Pass 1 keeps every line end and usually every column, and records
a *move* wherever its output differs in length from the source (a macro expansion, a rewritten
``dictionary`` line), so that a position in pass 2's text maps back to the source.
"""

from __future__ import annotations

from bisect import bisect_right

from tbsim.errors import SourcePos, TbsimError, TbsimWarning


def normalise_line_ends(text: str) -> str:
    return text.replace("\r\n", "\n").replace("\r", "\n") if "\r" in text else text


class SourceText:
    """The normalised text of one file, with offset -> (line, column) and line excerpts."""

    def __init__(self, filename: str, text: str) -> None:
        self.filename = filename
        self.text = normalise_line_ends(text)
        self._line_starts: list[int] | None = None
        self._lines: list[str] | None = None

    def _starts(self) -> list[int]:
        if self._line_starts is None:
            starts = [0]
            find = self.text.find
            at = find("\n")
            while at >= 0:
                starts.append(at + 1)
                at = find("\n", at + 1)
            self._line_starts = starts
        return self._line_starts

    def linecol(self, offset: int) -> tuple[int, int]:
        """1-based line and column of an offset into the normalised text."""
        starts = self._starts()
        offset = max(0, min(offset, len(self.text)))
        index = bisect_right(starts, offset) - 1
        return index + 1, offset - starts[index] + 1

    def line_text(self, line: int) -> str | None:
        if self._lines is None:
            self._lines = self.text.split("\n")
        if 1 <= line <= len(self._lines):
            return self._lines[line - 1]
        return None

    def pos(self, offset: int) -> SourcePos:
        line, col = self.linecol(offset)
        return SourcePos(self.filename, line, col)

    def pos_at(self, line: int, col: int) -> SourcePos:
        return SourcePos(self.filename, line, col)

    def error(self, message: str, pos: SourcePos | None) -> TbsimError:
        return TbsimError(message, pos, self.line_text(pos.line) if pos else None)

    def warning(self, message: str, pos: SourcePos | None) -> TbsimWarning:
        return TbsimWarning(message, pos, self.line_text(pos.line) if pos else None)


class OffsetMap:
    """Maps an offset in pass 1's output back to the source.

    ``moves`` are (out_start, out_end, src_start, src_end) for each output span whose length or
    line structure differs from its source; a position inside one maps to the span's start.
    """

    def __init__(self, moves: list[tuple[int, int, int, int]]) -> None:
        self.moves = moves
        self._out_starts = [m[0] for m in moves]

    def __bool__(self) -> bool:
        return bool(self.moves)

    def source_offset(self, out: int) -> int:
        index = bisect_right(self._out_starts, out) - 1
        if index < 0:
            return out
        out_start, out_end, src_start, src_end = self.moves[index]
        if out < out_end:
            return src_start
        return out - out_end + src_end
