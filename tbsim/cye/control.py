"""``ControlSystemCye``: the base class of control systems for Cye robots.

It accepts robots implementing ``SimpleCye`` (the loader rejects others with a "class conflict"
error, as TeamBots' cast did). TeamBots' Cye teams draw from unseeded Java generators
(``Math.random()``, ``new Random()``); :attr:`ControlSystemCye.math_random` is the run context's
seeded stand-in for ``Math.random()``, one stream per robot.
"""

from __future__ import annotations

from tbsim.jrandom import JavaRandom
from tbsim.kernel.control import ControlSystem


class ControlSystemCye(ControlSystem):
    """Base class for control systems of ``SimpleCye`` robots."""

    robot_kind = "SimpleCye"
    _math_random: JavaRandom | None = None

    @property
    def math_random(self) -> JavaRandom:
        """The seeded stand-in for Java's process-wide ``Math.random()`` (``next_double()``)."""
        if self._math_random is None:
            self._math_random = self.context.java_random("Math.random", self.robot.id)
        return self._math_random


class IdleCye(ControlSystemCye):
    """The bare ``ControlSystemCye``: every step returns OK and commands nothing."""

    #: reads no dictionary / --set option (see tbsim.plugins.options)
    declared_options = ()
