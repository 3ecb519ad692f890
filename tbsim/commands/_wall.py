"""``--wall-limit S`` for commands that run a scene in this process (``tbsim run``).

A run that lasts longer than S seconds of wall time is stopped with exit status 1 and a message
naming the step and, when one was running, the control system. The stop is a
:class:`WallLimitExceeded` raised in the main thread by a timer signal (it interrupts a
``time.sleep`` or a Python loop in a team's code; it derives from BaseException so that a team's
``except Exception`` does not swallow it). Should the main thread not stop within
``GRACE_S`` more seconds (stuck in C code, or a team that catches everything), a watchdog thread
prints the message and ends the process with ``os._exit(1)``: the limit is a bound either way.
"""

from __future__ import annotations

import os
import signal
import sys
import threading
from collections.abc import Iterator
from contextlib import contextmanager

from tbsim.errors import TbsimError

#: Seconds the watchdog waits after the limit before it ends the process itself.
GRACE_S = 5.0


class WallLimitExceeded(BaseException):
    """The run went past its wall-clock limit."""


class WallLimitError(TbsimError):
    """A run stopped by ``--wall-limit`` (exit status 1: the run did not finish)."""

    exit_status = 1


def check_wall_limit(value: float | None) -> None:
    if value is not None and not value > 0:  # also refuses NaN
        raise TbsimError(f"--wall-limit {value:g}: must be a positive number of seconds")


@contextmanager
def wall_limit(seconds: float | None) -> Iterator[None]:
    """Stop the body after ``seconds`` of wall time (nothing if None)."""
    if seconds is None:
        yield
        return
    check_wall_limit(seconds)
    done = threading.Event()
    in_main = threading.current_thread() is threading.main_thread()

    def watchdog() -> None:
        if not done.wait(seconds + (GRACE_S if in_main else 0.0)):
            sys.stderr.write(f"error: the run went past --wall-limit {seconds:g} s and did not stop;"
                             " ending the process\n")
            sys.stderr.flush()
            os._exit(1)

    def on_alarm(signum: int, frame: object) -> None:
        raise WallLimitExceeded()

    previous = None
    if in_main and hasattr(signal, "setitimer"):
        previous = signal.signal(signal.SIGALRM, on_alarm)
        signal.setitimer(signal.ITIMER_REAL, seconds)
    guard = threading.Thread(target=watchdog, name="tbsim-wall-limit", daemon=True)
    guard.start()
    try:
        yield
    except WallLimitExceeded as exc:
        raise WallLimitError(f"the run went past --wall-limit {seconds:g} s{_where(exc)}") from None
    finally:
        done.set()
        if previous is not None:
            signal.setitimer(signal.ITIMER_REAL, 0)
            signal.signal(signal.SIGALRM, previous)


def _where(exc: BaseException) -> str:
    """Where the stop happened: the kernel's step and the control system it was calling."""
    position = getattr(exc, "tbsim_position", None)  # set by Kernel.run_trial
    if position is None:
        return ""
    text = f" at step {position.steps} (t = {position.sim_time} ms)"
    c = position.controller
    robot = getattr(c, "robot", None)
    if c is not None and robot is not None:
        text += (f", in step() of control system {type(c).__name__} of robot"
                 f" {getattr(robot, 'id', '?')}")
    return text
