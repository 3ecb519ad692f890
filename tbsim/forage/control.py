"""Control-system base classes for N150 robots (forage spec §1.8).

``ControlSystemMFN150`` accepts ``MultiForageN150`` robots (``MultiForageN150Sim``) and
``ControlSystemSN150`` any ``SimpleN150`` (both N150 classes); the loader rejects other robot types
with a "class conflict" error, as TeamBots' cast did. The lifecycle is the one of every tbsim control
system (:class:`tbsim.kernel.control.ControlSystem`): TeamBots' ``Configure()``/``TakeStep()`` are
``configure()``/``step()``.

**Deliberate difference:** TeamBots' forage teams draw from Java's unseeded ``Math.random()`` and,
in one case, a clock-seeded ``Random``. :attr:`ControlSystemSN150.math_random` is the seeded
substitute: a ``java.util.Random`` per control system, seeded from its loader seed (salted so that
it is independent of a ``Random(seed)`` the team makes itself).
"""

from __future__ import annotations

from tbsim.jrandom import JavaRandom
from tbsim.kernel.control import ControlSystem

#: XOR-ed into a control system's seed to seed its Math.random() substitute ("Math")
MATH_RANDOM_SALT = 0x4D617468


class ControlSystemSN150(ControlSystem):
    """Base class for control systems of ``SimpleN150`` robots."""

    robot_kind = "SimpleN150"
    _math_random: JavaRandom | None = None

    @property
    def math_random(self) -> JavaRandom:
        """The seeded stand-in for Java's process-wide ``Math.random()`` (``next_double()``)."""
        if self._math_random is None:
            self._math_random = JavaRandom(self.seed ^ MATH_RANDOM_SALT)
        return self._math_random


class ControlSystemMFN150(ControlSystemSN150):
    """Base class for control systems of ``MultiForageN150`` robots (vision, gripper, radio)."""

    robot_kind = "MultiForageN150"
