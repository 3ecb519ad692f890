"""A one-line progress bar with an ETA on stderr, silent unless stderr is a terminal."""

from __future__ import annotations

import sys
import time
from typing import TextIO


def _clock(seconds: float) -> str:
    s = int(round(seconds))
    h, rem = divmod(s, 3600)
    m, s = divmod(rem, 60)
    return f"{h}:{m:02d}:{s:02d}" if h else f"{m}:{s:02d}"


class Progress:
    """``[#####-----] 12/30 games 40%  0:41 elapsed, ETA 1:02  (1 failed)``.

    The ETA extrapolates from the games finished in this session (resumed rows are counted as
    done but not timed). ``enabled=None`` means: only when ``stream`` is a terminal.
    """

    def __init__(self, total: int, done: int = 0, *, stream: TextIO | None = None,
                 enabled: bool | None = None, width: int = 24, what: str = "games") -> None:
        self.stream = stream if stream is not None else sys.stderr
        self.enabled = self.stream.isatty() if enabled is None else enabled
        self.total = total
        self.done = done
        self.resumed = done
        self.failed = 0
        self.width = width
        self.what = what
        self.t0 = time.monotonic()
        self._shown = False

    def line(self) -> str:
        frac = self.done / self.total if self.total else 1.0
        filled = int(round(frac * self.width))
        elapsed = time.monotonic() - self.t0
        fresh = self.done - self.resumed
        left = self.total - self.done
        if left == 0:
            eta = "done"
        elif fresh > 0:
            eta = "ETA " + _clock(elapsed / fresh * left)
        else:
            eta = "ETA --:--"
        extra = f"  ({self.failed} failed)" if self.failed else ""
        return (f"[{'#' * filled}{'-' * (self.width - filled)}] {self.done}/{self.total} {self.what} "
                f"{frac:4.0%}  {_clock(elapsed)} elapsed, {eta}{extra}")

    def show(self) -> None:
        if self.enabled:
            self.stream.write("\r" + self.line() + "\x1b[K")
            self.stream.flush()
            self._shown = True

    def advance(self, failed: bool = False) -> None:
        self.done += 1
        self.failed += bool(failed)
        self.show()

    def close(self) -> None:
        if self.enabled and self._shown:
            self.stream.write("\n")
            self.stream.flush()
            self._shown = False
