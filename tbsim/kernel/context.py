"""The run context: everything one run owns that would otherwise hide in module globals.

A :class:`RunContext` belongs to one :class:`~tbsim.kernel.Kernel` (or one batch task). It holds

* the **math mode** of the run (``"exact"`` or ``"fast"``), activated by the kernel whenever it
  builds or steps a world, so two kernels in one process can use different modes;
* the **learners** of the run: learning control systems keep their agents here, so weights survive
  the kernel's per-trial rebuild of control systems, and two runs never share one;
* **shared state** standing in for Java ``static`` fields: one dict per owner (usually a team class),
  shared by every robot of the run and kept across trials, as Java's statics are within one JVM run;
* **seeded streams** replacing TeamBots' unseeded ``Math.random()``: ``random_seed(*key)`` mixes the
  run's seed with a stable key of the consumer, so streams are independent across seeds and across
  consumers, and each run is bit-reproducible.

Control systems reach it as ``self.context``, objects as ``world.context``.
"""

from __future__ import annotations

import hashlib
from collections.abc import Callable
from typing import Any

from tbsim import jmath
from tbsim.jrandom import JavaRandom

__all__ = ["RunContext"]

_MASK64 = (1 << 64) - 1


class RunContext:
    """State owned by one run (see the module docstring)."""

    def __init__(self, *, math: str = "exact", seed: int = 0) -> None:
        if math not in jmath.MODES:
            raise ValueError(f"unknown math mode {math!r}; choose one of {', '.join(jmath.MODES)}")
        self.math = math
        #: the run's seed (the scene's or the one passed to the kernel)
        self.seed = int(seed)
        #: learner name -> stored learner (see controllers.learning.store.StoredLearner)
        self.learners: dict[str, Any] = {}
        self._shared: dict[str, dict[str, Any]] = {}

    def activate(self) -> None:
        """Make this run's math mode the one the simulation computes with (called by the kernel
        on entry to every method that builds or steps a world)."""
        if jmath.mode() != self.math:
            jmath.use(self.math)

    def shared_state(self, owner: str, init: Callable[[], dict[str, Any]] | None = None) -> dict[str, Any]:
        """The dict standing for ``owner``'s Java static fields in this run (created on first use,
        from ``init()`` if given); every robot of the run sees the same dict, across trials."""
        state = self._shared.get(owner)
        if state is None:
            state = init() if init is not None else {}
            self._shared[owner] = state
        return state

    def random_seed(self, *key: object) -> int:
        """A 64-bit seed for one consumer of randomness: the run's seed and ``key`` (e.g. an object
        id and a purpose string) through BLAKE2b, so nearby seeds and keys give unrelated streams."""
        text = repr((self.seed & _MASK64,) + tuple(key)).encode("utf-8")
        digest = hashlib.blake2b(text, digest_size=8, person=b"tbsim-run").digest()
        value = int.from_bytes(digest, "little")
        return value - (1 << 64) if value >= 1 << 63 else value  # a Java long

    def java_random(self, *key: object) -> JavaRandom:
        """A ``java.util.Random`` seeded with :meth:`random_seed` of ``key``."""
        return JavaRandom(self.random_seed(*key))
