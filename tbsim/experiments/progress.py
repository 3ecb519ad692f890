"""Progress of learning runs that live in other processes: it counts the rows the runs append to
their CSV files. On a terminal it draws a bar; otherwise (a log file, a pipe) it writes a line
with the ETA every ``line_period`` seconds, so a long unattended run still says where it is."""

from __future__ import annotations

import os
import sys
import threading
import time
from collections.abc import Sequence
from typing import TextIO

__all__ = ["ProgressBar", "CsvRowCounter", "watch_rows"]


class ProgressBar:
    """``[#####.....]  123/1000 episodes  45.6/s  ETA 0:19`` on stderr when it is a terminal."""

    def __init__(self, total: int, label: str = "episodes", stream: TextIO | None = None,
                 enabled: bool | None = None, lines: bool | None = None,
                 line_period: float = 30.0) -> None:
        self.total = max(0, int(total))
        self.label = label
        self.stream = stream if stream is not None else sys.stderr
        tty = self.stream.isatty()
        self.enabled = tty if enabled is None else enabled
        #: one line per ``line_period`` seconds instead of a redrawn bar (default: off a terminal)
        self.lines = (not tty) if lines is None else lines
        self.line_period = line_period
        self.start_count: int | None = None
        self.t0 = time.monotonic()
        self.count = 0
        self._last_draw = 0.0
        self._drawn = -1

    def update(self, count: int, force: bool = False) -> None:
        self.count = count
        if self.start_count is None:
            self.start_count = count
            self.t0 = time.monotonic()
        if not self.enabled:
            return
        now = time.monotonic()
        period = self.line_period if self.lines else 0.2
        if not force and (now - self._last_draw < period or
                          (self.lines and self._drawn < 0 and now - self.t0 < period)):
            return
        if self.lines and force and count == self._drawn:
            return
        self._last_draw = now
        self._drawn = count
        frac = min(1.0, count / self.total) if self.total else 1.0
        rate = (count - self.start_count) / max(now - self.t0, 1e-9)
        left = (self.total - count) / rate if rate > 0 else float("nan")
        eta = "--:--" if left != left else _hms(left)
        if self.lines:
            self.stream.write(f"progress: {count}/{self.total} {self.label} ({100 * frac:.1f}%), "
                              f"{rate:.1f}/s, elapsed {_hms(now - self.t0)}, ETA {eta}\n")
        else:
            width = 30
            bar = "#" * int(frac * width) + "." * (width - int(frac * width))
            self.stream.write(f"\r[{bar}] {count}/{self.total} {self.label}  {rate:.1f}/s  "
                              f"ETA {eta} ")
        self.stream.flush()

    def close(self) -> None:
        if self.enabled:
            if self._drawn != self.count:
                self.update(self.count, force=True)
            if not self.lines:
                self.stream.write("\n")
            self.stream.flush()


def _hms(seconds: float) -> str:
    s = int(seconds)
    return f"{s // 3600}:{s // 60 % 60:02d}:{s % 60:02d}" if s >= 3600 else f"{s // 60}:{s % 60:02d}"


class CsvRowCounter:
    """Counts data rows (lines after the header) of files that grow; cheap to call often."""

    def __init__(self, paths: Sequence[str]) -> None:
        self.paths = list(paths)
        self._offset = [0] * len(self.paths)
        self._lines = [0] * len(self.paths)

    def count(self) -> int:
        total = 0
        for i, p in enumerate(self.paths):
            try:
                size = os.path.getsize(p)
            except OSError:
                continue
            if size < self._offset[i]:  # truncated (a resumed run dropped rows)
                self._offset[i] = 0
                self._lines[i] = 0
            if size > self._offset[i]:
                with open(p, "rb") as f:
                    f.seek(self._offset[i])
                    chunk = f.read(size - self._offset[i])
                cut = chunk.rfind(b"\n") + 1
                self._lines[i] += chunk[:cut].count(b"\n")
                self._offset[i] += cut
            total += max(0, self._lines[i] - 1)
        return total


def watch_rows(bar: ProgressBar, counter: CsvRowCounter, stop: threading.Event,
               period: float = 0.3) -> threading.Thread:
    """Update ``bar`` from ``counter`` in a daemon thread until ``stop`` is set."""

    def loop() -> None:
        while not stop.wait(period):
            bar.update(counter.count())
        bar.update(counter.count(), force=True)

    t = threading.Thread(target=loop, name="tbsim-progress", daemon=True)
    if bar.enabled:
        t.start()
    return t
