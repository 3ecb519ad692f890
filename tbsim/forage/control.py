"""Control-system base classes for N150 robots (forage spec §1.8).

``ControlSystemMFN150`` accepts ``MultiForageN150`` robots (``MultiForageN150Sim``) and
``ControlSystemSN150`` any ``SimpleN150`` (both N150 classes); the loader rejects other robot types
with a "class conflict" error, as TeamBots' cast did. The lifecycle is the one of every tbsim control
system (:class:`tbsim.kernel.control.ControlSystem`): TeamBots' ``Configure()``/``TakeStep()`` are
``configure()``/``step()``.

**Deliberate difference:** TeamBots' forage teams draw from Java's unseeded ``Math.random()`` and,
in one case, a clock-seeded ``Random``. :attr:`ControlSystemSN150.math_random` is the seeded
substitute: the run's stream for this robot (:func:`tbsim.randomness.math_random`, key
``(team class name, robot id, "Math.random")``), independent across seeds and robots and carried
on across trials; :meth:`ControlSystemSN150.clock_seed` stands for ``System.currentTimeMillis()``.
"""

from __future__ import annotations

from tbsim.jrandom import JavaRandom
from tbsim.kernel.control import ControlSystem
from tbsim.randomness import math_random


class ControlSystemSN150(ControlSystem):
    """Base class for control systems of ``SimpleN150`` robots."""

    robot_kind = "SimpleN150"
    _math_random: JavaRandom | None = None

    @property
    def math_random(self) -> JavaRandom:
        """The seeded stand-in for Java's process-wide ``Math.random()`` (``next_double()``)."""
        if self._math_random is None:
            self._math_random = math_random(self.context, type(self).__name__, self.robot.get_id(), "Math.random")
        return self._math_random

    def clock_seed(self, purpose: str) -> int:
        """A seed standing for the wall clock a team seeds a ``Random`` from (``purpose`` names it)."""
        return self.context.random_seed(type(self).__name__, self.robot.get_id(), purpose)


class ControlSystemMFN150(ControlSystemSN150):
    """Base class for control systems of ``MultiForageN150`` robots (vision, gripper, radio)."""

    robot_kind = "MultiForageN150"
