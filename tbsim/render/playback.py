"""A scene being watched: run / pause / single step / restart, speed, trials and errors.

This is the viewer's engine, kept free of any GUI so it can be tested headless. The window calls
:meth:`Playback.tick` from its event loop; each call runs only the steps that are *due* (real time
× the speed factor, or as many as fit in a short time budget when the speed is "as fast as
possible") and returns, so the event loop is never blocked for long. A step that raises (a
control system's error, or anything else) pauses the playback and is kept in :attr:`error` for the
window to show; nothing propagates out of :meth:`tick`.
"""

from __future__ import annotations

import time
from collections import deque
from collections.abc import Callable
from typing import Any

from tbsim.render.scene import record_trails, shown_time

#: Speed factors offered by the viewer; ``None`` means as fast as possible.
SPEEDS: tuple[float | None, ...] = (0.1, 0.25, 0.5, 1.0, 2.0, 4.0, 8.0, 16.0, None)


def speed_label(speed: float | None) -> str:
    return "fastest" if speed is None else f"×{speed:g}"


def parse_speed(text: str) -> float | None:
    """``"2"``, ``"x2"``, ``"×0.5"`` → a factor; ``"max"`` / ``"fastest"`` → None."""
    t = text.strip().lower().lstrip("x×")
    if t in ("max", "fastest", "fast", "inf"):
        return None
    value = float(t)
    if not value > 0:
        raise ValueError(f"speed must be positive, not {text!r}")
    return value


class Playback:
    """Steps a kernel made by ``make_kernel()`` at a chosen pace, one bounded slice at a time."""

    #: Never let a slow machine build up more than this much wall time of overdue steps.
    MAX_LAG_S = 0.25

    def __init__(self, make_kernel: Callable[[], Any], *, speed: float | None = 1.0,
                 clock: Callable[[], float] = time.monotonic) -> None:
        self.clock = clock
        self.speed = speed
        self.kernel: Any = None
        self.make_kernel = make_kernel
        self.running = False
        self.finished = False
        self.error: BaseException | None = None
        self._debt = 0.0  # steps due but not yet run
        self._last = 0.0
        self._rate: deque[tuple[float, int]] = deque(maxlen=64)
        self._install(make_kernel())

    # -- (re)loading --------------------------------------------------------------------------
    def _install(self, kernel: Any) -> None:
        kernel.start_trial()
        self.kernel = kernel
        self._quit_done = False
        self.finished = False
        self.error = None
        self._debt = 0.0
        self._rate.clear()
        self._sim_ms_run = 0  # simulated ms stepped since loading (for the measured speed)

    def _retire(self) -> None:
        """Give the current kernel's control systems their quit(), once."""
        k = self.kernel
        if k is not None and not self._quit_done:
            self._quit_done = True
            try:
                k.quit()
            except Exception:  # a control system failing to quit must not block a restart
                pass

    def restart(self) -> None:
        """Rebuild the scene from scratch (a new kernel: same file, seed and options)."""
        was_running = self.running
        kernel = self.make_kernel()  # may raise a TbsimError: then nothing changes
        self._retire()
        self._install(kernel)
        if was_running:
            self.start()

    def open(self, make_kernel: Callable[[], Any]) -> None:
        """Switch to another scene; on a load error the current one stays."""
        kernel = make_kernel()
        self.running = False
        self._retire()
        self.make_kernel = make_kernel
        self._install(kernel)

    def close(self) -> None:
        """Stop for good (the window closed): quit the control systems; the kernel stays readable."""
        self.running = False
        self._retire()

    # -- controls -----------------------------------------------------------------------------
    def start(self) -> None:
        if self.finished or self.error is not None:
            return
        self.running = True
        self._last = self.clock()
        self._debt = 0.0

    def pause(self) -> None:
        self.running = False

    def toggle(self) -> None:
        self.pause() if self.running else self.start()

    def set_speed(self, speed: float | None) -> None:
        self.speed = speed
        self._last = self.clock()
        self._debt = min(self._debt, 1.0)
        self._rate.clear()  # the measured speed starts afresh at the new setting

    def single_step(self) -> int:
        """Pause and run exactly one step."""
        self.running = False
        return self._advance(1, None)

    # -- the paced loop -----------------------------------------------------------------------
    def tick(self, budget_s: float = 0.04) -> int:
        """Run the steps due now, but for at most ``budget_s`` of wall time; returns how many ran."""
        if not self.running:
            return 0
        now = self.clock()
        deadline = now + budget_s
        if self.speed is None:
            n = self._advance(None, deadline)
        else:
            dt_s = self.kernel.timestep / 1000.0
            self._debt += (now - self._last) * self.speed / dt_s
            self._last = now
            self._debt = min(self._debt, max(1.0, self.MAX_LAG_S * self.speed / dt_s))
            due = int(self._debt)
            n = self._advance(due, deadline) if due else 0
            self._debt -= n
        if n:
            self._rate.append((self.clock(), self._sim_ms_run))
        return n

    def _advance(self, count: int | None, deadline: float | None) -> int:
        """Run up to ``count`` steps (None: no limit) until ``deadline``; handles trial ends."""
        k = self.kernel
        if self.finished or self.error is not None:
            return 0
        ran = 0
        trails = self._record_trails
        try:
            while count is None or ran < count:
                ended = k.step()
                ran += 1
                trails(k.world)
                if ended:
                    k.end_trial()
                    if k.trial + 1 < k.trials:
                        k.start_trial()
                    else:
                        self.finished = True
                        self.running = False
                        self._retire()
                        break
                if deadline is not None and self.clock() >= deadline:
                    break
        except Exception as exc:  # shown by the window; the kernel has named the robot and step
            self.error = exc
            self.running = False
        self._sim_ms_run += ran * k.timestep
        return ran

    @staticmethod
    def _record_trails(world: Any) -> None:
        record_trails(world)  # always kept, so switching trails on shows them at once

    # -- what the window shows ------------------------------------------------------------------
    @property
    def world(self) -> Any:
        return self.kernel.world

    def sim_time(self) -> int:
        return shown_time(self.kernel)

    def measured_speed(self) -> float | None:
        """Simulated seconds per wall second over the last second or so (None if unknown)."""
        now = self.clock()
        pts = [(t, s) for t, s in self._rate if now - t <= 1.5]
        if len(pts) < 2 or not self.running:
            return None
        (t0, s0), (t1, s1) = pts[0], pts[-1]
        if t1 <= t0 or s1 < s0:
            return None
        return (s1 - s0) / 1000.0 / (t1 - t0)

    def score(self) -> tuple[int, int] | None:
        ball = getattr(self.kernel.world, "ball", None)
        if ball is None or not hasattr(ball, "west_score"):
            return None
        return ball.west_score, ball.east_score

    def state_word(self) -> str:
        if self.error is not None:
            return "stopped by an error"
        if self.finished:
            return "finished"
        return "running" if self.running else "paused"

    def status_text(self) -> str:
        """One line: state, trial, step, clock, score, speed."""
        from tbsim.render.scene import clock_text

        k = self.kernel
        parts = [self.state_word()]
        if k.trials > 1:
            parts.append(f"trial {k.trial + 1}/{k.trials}")
        parts.append(f"step {k.steps}")
        parts.append(clock_text(self.sim_time()))
        sc = self.score()
        if sc is not None:
            parts.append(f"West {sc[0]} : {sc[1]} East")
        speed = speed_label(self.speed)
        measured = self.measured_speed()
        if measured is not None:
            shown = f"{measured:.0f}" if measured >= 10 else f"{measured:.2g}"
            speed += f" (now {shown}× real time)"
        parts.append(speed)
        return "   ".join(parts)

    def error_text(self) -> str:
        exc = self.error
        if exc is None:
            return ""
        fmt = getattr(exc, "format", None)
        text = fmt() if callable(fmt) else f"{type(exc).__name__}: {exc}"
        return text
