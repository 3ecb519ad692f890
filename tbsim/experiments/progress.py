"""A progress bar for learning runs that live in other processes: it counts the rows the runs
append to their CSV files. It draws only on a terminal and is silent otherwise."""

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
                 enabled: bool | None = None) -> None:
        self.total = max(0, int(total))
        self.label = label
        self.stream = stream if stream is not None else sys.stderr
        self.enabled = self.stream.isatty() if enabled is None else enabled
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
        if not force and now - self._last_draw < 0.2:
            return
        self._last_draw = now
        self._drawn = count
        width = 30
        frac = min(1.0, count / self.total) if self.total else 1.0
        bar = "#" * int(frac * width) + "." * (width - int(frac * width))
        rate = (count - self.start_count) / max(now - self.t0, 1e-9)
        left = (self.total - count) / rate if rate > 0 else float("nan")
        eta = "--:--" if left != left else f"{int(left) // 60}:{int(left) % 60:02d}"
        self.stream.write(f"\r[{bar}] {count}/{self.total} {self.label}  {rate:.1f}/s  ETA {eta} ")
        self.stream.flush()

    def close(self) -> None:
        if self.enabled:
            if self._drawn != self.count:
                self.update(self.count, force=True)
            self.stream.write("\n")
            self.stream.flush()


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
