"""``ControlSystemCapture``: the base class of capture-the-flag control systems.

It accepts ``Capture`` robots (:class:`tbsim.ctf.robot.CaptureSim`). :attr:`math_random` stands in
for Java's ``Math.random()``: like the JVM's, it is **one** stream for the whole run, shared by
every robot and kept across trials, drawn in the order the control systems use it; tbsim seeds it
from the run's seed (``context.java_random``) where the JVM seeded it from the clock.
"""

from __future__ import annotations

from tbsim.jrandom import JavaRandom
from tbsim.kernel.control import ControlSystem

#: the shared-state owner and key of the run's Math.random() stand-in
MATH_OWNER = "java.lang.Math"


def math_random(context) -> JavaRandom:  # type: ignore[no-untyped-def]
    """The run's ``Math.random()`` stream (created on first use from the run's seed)."""
    state = context.shared_state(MATH_OWNER)
    rng = state.get("random")
    if rng is None:
        rng = state["random"] = context.java_random(MATH_OWNER, "random")
    return rng  # type: ignore[no-any-return]


class ControlSystemCapture(ControlSystem):
    """Base class for control systems of ``Capture`` robots."""

    robot_kind = "Capture"
    java_name = "EDU.gatech.cc.is.abstractrobot.ControlSystemCapture"

    @property
    def math_random(self) -> JavaRandom:
        """The run's shared stand-in for ``Math.random()`` (``next_double()``)."""
        return math_random(self.context)
