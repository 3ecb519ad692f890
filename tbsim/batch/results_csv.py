"""The results CSV of a batch: one complete line per game, written so that a kill loses nothing.

Each row is a single physical line (error text is flattened to one line) written with one
``write`` call, then flushed and fsynced; a game is recorded only once its whole line is on disk.
A batch that was killed (Ctrl-C, SIGKILL, power loss) is resumed by opening the same file again:
complete rows are read back, a torn last line (no newline, or the wrong number of fields) is cut
off, and the games whose key is already there are not played again. When the batch ends, the
file is rewritten in run order (through a temporary file and an atomic rename), so the same
command gives the same rows whatever ``--jobs`` and backend (wall times aside).
"""

from __future__ import annotations

import csv
import dataclasses
import io
import os
from collections.abc import Iterable
from pathlib import Path

from tbsim.batch.specs import GameResult, run_key
from tbsim.errors import TbsimError

COLUMNS = (
    "run", "file", "seed", "west_team", "east_team", "west_score", "east_score", "steps",
    "sim_time_ms", "wall_s", "status", "error", "options", "math", "timeout", "goals",
)


def _goals_text(goals: Iterable[tuple[int, int, int]]) -> str:
    return ";".join(f"{t}:{w}-{e}" for t, w, e in goals)


def _parse_goals(text: str) -> tuple[tuple[int, int, int], ...]:
    out = []
    for item in filter(None, text.split(";")):
        t, score = item.split(":")
        w, e = score.split("-")
        out.append((int(t), int(w), int(e)))
    return tuple(out)


def _opt_int(text: str) -> int | None:
    return int(text) if text != "" else None


def result_to_row(r: GameResult) -> list[str]:
    def s(v: object) -> str:
        return "" if v is None else str(v)

    return [
        str(r.index), r.file, str(r.seed), r.west_team, r.east_team, s(r.west_score), s(r.east_score),
        s(r.steps), s(r.sim_time_ms), f"{r.wall_s:.3f}", r.status, " ".join(r.error.split()),
        r.options, r.math, str(r.timeout), _goals_text(r.goals),
    ]


def row_to_result(row: dict[str, str]) -> GameResult:
    return GameResult(
        index=int(row["run"]), file=row["file"], seed=int(row["seed"]), west_team=row["west_team"],
        east_team=row["east_team"], options=row["options"], math=row["math"],
        timeout=int(row["timeout"]), status=row["status"], west_score=_opt_int(row["west_score"]),
        east_score=_opt_int(row["east_score"]), steps=_opt_int(row["steps"]),
        sim_time_ms=_opt_int(row["sim_time_ms"]), wall_s=float(row["wall_s"] or 0.0),
        goals=_parse_goals(row["goals"]), error=row["error"],
    )


def format_line(values: list[str]) -> str:
    buf = io.StringIO()
    csv.writer(buf, lineterminator="\n").writerow(values)
    return buf.getvalue()


class ResultsFile:
    """An append-only results CSV that can be resumed; see the module docstring."""

    def __init__(self, path: str | os.PathLike[str]) -> None:
        self.path = Path(path)
        self.finished: dict[tuple[str, ...], GameResult] = {}
        self.torn = False  # a torn last line was found and cut off
        self._fd: int | None = None

    def open(self) -> "ResultsFile":
        """Read back what is there (if anything), cut a torn tail, and open for appending."""
        header = format_line(list(COLUMNS))
        if self.path.exists() and self.path.stat().st_size > 0:
            self._read_back(header)
        else:
            if self.path.parent and not self.path.parent.exists():
                raise TbsimError(f"--out {self.path}: the directory {self.path.parent} does not exist")
            self._write_whole([])
        try:
            self._fd = os.open(self.path, os.O_WRONLY | os.O_APPEND)
        except OSError as exc:
            raise TbsimError(f"--out {self.path}: cannot write: {exc.strerror}") from exc
        return self

    def _read_back(self, header: str) -> None:
        try:
            data = self.path.read_bytes().decode("utf-8")
        except (OSError, UnicodeDecodeError) as exc:
            raise TbsimError(f"--out {self.path}: cannot read it back to resume: {exc}") from exc
        lines = data.splitlines(keepends=True)
        if not lines or lines[0] != header:
            if len(lines) == 1 and not lines[0].endswith("\n") and header.startswith(lines[0]):
                lines = []  # killed while writing the header
            else:
                raise TbsimError(f"--out {self.path}: not a tbsim batch results file (its header "
                                 "differs); choose another --out or delete it")
        good = lines[:1] or [header]
        for i, line in enumerate(lines[1:], start=2):
            last = i == len(lines)
            try:
                if not line.endswith("\n"):
                    raise ValueError("no newline")
                values = next(csv.reader([line]))
                if len(values) != len(COLUMNS):
                    raise ValueError("wrong number of fields")
                result = row_to_result(dict(zip(COLUMNS, values)))
            except (ValueError, KeyError, StopIteration) as exc:
                if last:
                    self.torn = True
                    break
                raise TbsimError(f"{self.path}:{i}:1: broken results row ({exc}); fix or delete it") from exc
            self.finished.setdefault(result.key, result)
            good.append(line)
        if self.torn or lines[:1] != good[:1]:
            self._write_whole(good)

    def _write_whole(self, lines: list[str]) -> None:
        """Replace the file atomically with the header and ``lines`` (complete rows)."""
        header = format_line(list(COLUMNS))
        body = "".join(lines if lines and lines[0] == header else [header, *lines])
        tmp = self.path.with_name(self.path.name + ".tmp")
        try:
            with open(tmp, "w", encoding="utf-8", newline="") as f:
                f.write(body)
                f.flush()
                os.fsync(f.fileno())
            os.replace(tmp, self.path)
        except OSError as exc:
            raise TbsimError(f"--out {self.path}: cannot write: {exc.strerror}") from exc

    def is_finished(self, file: str, seed: int, west: str, east: str, options: str, math: str,
                    timeout: int) -> bool:
        return run_key(file, seed, west, east, options, math, timeout) in self.finished

    def append(self, result: GameResult) -> None:
        """Write one complete row with a single write, then flush and fsync it."""
        assert self._fd is not None, "open() first"
        data = format_line(result_to_row(result)).encode("utf-8")
        os.write(self._fd, data)
        os.fsync(self._fd)
        self.finished.setdefault(result.key, result)

    def drop(self, keys: Iterable[tuple[str, ...]]) -> None:
        """Forget (and remove from the file) the rows with these keys, e.g. to retry failures."""
        gone = set(keys)
        if not gone:
            return
        for k in gone:
            self.finished.pop(k, None)
        self.close()
        self._write_whole([format_line(result_to_row(r)) for r in self.finished.values()])
        self._fd = os.open(self.path, os.O_WRONLY | os.O_APPEND)

    def close(self) -> None:
        if self._fd is not None:
            os.close(self._fd)
            self._fd = None

    def rewrite_in_order(self, keys_in_order: list[tuple[str, ...]]) -> None:
        """Rewrite the file atomically: rows in ``keys_in_order`` first, in that order, then others."""
        self.close()
        rows, seen = [], set()
        for k in keys_in_order:
            if k in self.finished and k not in seen:
                rows.append(self.finished[k])
                seen.add(k)
        rows += [r for k, r in self.finished.items() if k not in seen]
        rows = [dataclasses.replace(r, index=i) for i, r in enumerate(rows)]
        self._write_whole([format_line(result_to_row(r)) for r in rows])
