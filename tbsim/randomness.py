"""Stand-ins for TeamBots' unseeded ``Math.random()``, drawn from the run's seeded streams.

Java's ``Math.random()`` is one process-wide generator seeded from the clock, so TeamBots' games
that call it differ from run to run; tbsim can only match their *distributions*. Every consumer
(a robot's control system, a squiggle ball, a noise schema) gets its own ``java.util.Random``
seeded by :meth:`tbsim.kernel.context.RunContext.random_seed` from the run's seed and a stable
key, so streams are independent across seeds and consumers and each run is bit-reproducible.

The stream is kept in the run's shared state, so (as Java's single generator does) it carries on
across trials instead of restarting with every rebuilt world. Generators TeamBots seeds from the
``.dsc`` (the ball's noise, attractors, ``Random(seed)`` in the noise schemas) are not made
here: they keep Java's exact seeding. docs/randomness.md lists which is which.
"""

from __future__ import annotations

from typing import Any

from tbsim.jrandom import JavaRandom

__all__ = ["math_random", "use_one_stream"]

#: shared-state owner holding every Math.random() stand-in of a run
_OWNER = "java.lang.Math.random"
#: the key under which use_one_stream() puts the run's single generator
_ONE = ("*",)


def math_random(context: Any, *key: object) -> JavaRandom:
    """The run's ``Math.random()`` stand-in for the consumer named by ``key``.

    ``key`` is stable across runs, e.g. ``("DoogHeteroG", robot_id, "stuck heading")``; the same
    key in the same run gives the same generator object (its draws continue across trials).
    """
    streams: dict[tuple[object, ...], JavaRandom] = context.shared_state(_OWNER)
    rng = streams.get(_ONE) or streams.get(key)
    if rng is None:
        rng = streams[key] = context.java_random(*key)
    return rng


def use_one_stream(context: Any, seed: int) -> JavaRandom:
    """Make every consumer of the run draw from one ``java.util.Random(seed)``, in call order.

    That is Java's own arrangement (one process-wide generator), so a Java run whose
    ``Math.random()`` generator was seeded with ``seed`` after loading replays bit for bit: the
    stock-team tests use it to check the ports exactly. Call before the first trial starts.
    """
    rng = JavaRandom(seed)
    context.shared_state(_OWNER)[_ONE] = rng
    return rng
