"""``v_WinnerTakeAll_va``: the strongest weighted schema wins (the Book domain's GainsDemo2).

Each embedded vector is rescaled by its weight (through ``setr``); the first one strictly longer
than the best so far *becomes* the stored value (the child's object itself, as in Clay). The
stored vector is zeroed with ``setr(0)`` before each evaluation, so when no schema is longer
than 0 the result is a zero vector keeping the previous winner's heading and signed zeros.
"""

from __future__ import annotations

from tbsim.controllers.clay.node import MAX_EMBEDDED, CachedVectorNode, Node, VectorNode, empty_slots


class v_WinnerTakeAll_va(CachedVectorNode):
    """The longest of the weighted embedded vectors (slots up to the first empty one)."""

    __slots__ = ("embedded", "weights")

    def __init__(self) -> None:
        super().__init__()
        self.embedded: list[Node | None] = empty_slots()
        self.weights: list[float] = [0.0] * MAX_EMBEDDED

    def add_term(self, node: VectorNode, weight: float) -> None:
        """Put ``node`` with ``weight`` into the first empty slot."""
        i = self.embedded.index(None)
        self.embedded[i] = node
        self.weights[i] = weight

    def update(self, t: int) -> None:
        best = self.last
        best.setr(0)
        for node, weight in zip(self.embedded, self.weights):
            if node is None:
                break
            tmp = node.value(t)
            tmp.setr(tmp.r * weight)
            if tmp.r > best.r:
                best = tmp
        self.last = best
