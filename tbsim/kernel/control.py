"""The control-system base class: what a team author subclasses.

One instance is made per ``robot`` line of a .dsc, exactly as TeamBots does. The kernel drives it
through this lifecycle (spec §3.6):

=====================  ==========================================================
``__init__()``         no arguments; the kernel then sets ``robot`` and ``seed``
``init()``             right after the robot is created (the world is still empty)
``configure()``        once, after every object has taken its load-time zero step
``trial_start()``      at the start of every trial
``step()``             every step, before any physics; returns OK, ERROR or DONE
``trial_end()``        at the end of every trial
``quit()``             once, when the run ends
=====================  ==========================================================

TeamBots' ``TrialInit``/``TrialEnd`` were never called by the original kernel; tbsim calls
``trial_start``/``trial_end``, which the stock teams leave empty, so games are unchanged.
"""

from __future__ import annotations

from typing import Any

#: ``step()`` return codes (TeamBots' CSSTAT_OK, CSSTAT_ERROR, CSSTAT_DONE).
OK = 0
ERROR = 1
DONE = 2


class ControlSystem:
    """Base class of every control system (team player).

    Attributes set by the kernel before :meth:`init`:

    ``robot``
        the robot this control system drives (for soccer a
        :class:`tbsim.soccer.robot.SocSmallSim`; its methods are the SocSmall sensor/actuator API).
    ``seed``
        the control system's seed from the loader's seed counter (spec §2.8). Use it (e.g.
        ``random.Random(self.seed)``) for any randomness, so that games stay reproducible.
    ``options``
        the scene's ``dictionary`` entries plus command-line ``--set`` values (strings).
    ``context``
        the run's :class:`tbsim.kernel.context.RunContext`: ``context.shared_state(key)`` for state
        Java keeps in ``static`` fields, ``context.java_random(*key)`` for seeded randomness.
    """

    #: Robot classes this control system accepts (checked by the kernel); ``None`` accepts any.
    robot_kind: str | None = None

    robot: Any = None
    seed: int = 0
    options: dict[str, str] = {}
    context: Any = None

    def init(self) -> None:
        """Called right after the robot is created. The world is not built yet: use configure()."""

    def configure(self) -> None:
        """Called once after all objects exist and took their zero step: build state here."""

    def trial_start(self) -> None:
        """Called at the start of each trial (after configure for the first)."""

    def step(self) -> int:
        """Called every simulation step before physics. Read sensors, set actuators, return OK."""
        return OK

    def trial_end(self) -> None:
        """Called at the end of each trial."""

    def quit(self) -> None:
        """Called once when the run ends."""
