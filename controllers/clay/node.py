"""The Clay node base classes: values at a time stamp, cached as TeamBots' Clay caches them.

Clay (TeamBots' ``EDU.gatech.cc.is.clay``) builds behaviours as a graph of nodes. Every node has a
``value(t)``, where ``t`` is the robot's time stamp in ms (``robot.get_time()``), or −1 for "now,
whatever the cache says". A node pulls the values of the nodes embedded in it, so evaluating the
root of a graph evaluates exactly the branches it needs, and a node shared by two parents is
computed once per time stamp.

The caching rule is part of the observable behaviour (stock-teams §6.2, §6.6 trap 3): a
:class:`CachedVectorNode` starts with ``last = Vec2()`` = (1, 0) and ``lasttime = 0`` and
recomputes only when ``t > lasttime`` or ``t == -1``, so at the first step (``t = 0``) it is
**not** evaluated and yields the unit East vector. It always returns a new ``Vec2(last.x, last.y)`` (heading and length
recomputed from x and y), never ``last`` itself.

In the compiled build (node.pxd) these are extension types; nodes written in Python subclass them
as usual. Writing a node: subclass :class:`CachedVectorNode` and implement
:meth:`CachedVectorNode.update`, which recomputes ``self.last`` (by assignment or in place); or
subclass :class:`VectorNode`, :class:`BooleanNode`, :class:`IntNode` or :class:`VectorArrayNode`
and implement ``value`` (uncached, or with a cache of your own). Nodes that compose others keep
them in ``embedded`` (Clay's fixed arrays of 20 slots; an empty slot is ``None`` and ends the list).
"""

from __future__ import annotations

from tbsim.geometry.vec2 import Vec2, vector

#: Number of slots in Clay's ``embedded`` arrays (v_StaticWeightedSum_va, v_Select_vai, i_Merge_ba).
MAX_EMBEDDED = 20


class Node:
    """A Clay node: anything with a value at a time stamp."""

    __slots__ = ()

    def value(self, t: int) -> object:
        """The node's value at time stamp ``t`` (ms; −1 forces a fresh evaluation)."""
        raise NotImplementedError


class VectorNode(Node):
    """A node whose value is a vector (Clay's ``NodeVec2``). Uncached unless a subclass caches."""

    __slots__ = ()

    def value(self, t: int) -> Vec2:
        raise NotImplementedError


class CachedVectorNode(VectorNode):
    """A vector node with Clay's usual cache (the combinators: Average, Avoid, Swirl, ...).

    Fresh iff ``t > lasttime or t == -1``; ``lasttime`` advances only for ``t > 0``. The value is
    rebuilt as ``Vec2(last.x, last.y)`` on every call, so callers may mutate what they get.
    """

    __slots__ = ("lasttime", "last")

    def __init__(self) -> None:
        self.lasttime = 0
        self.last = Vec2()

    def value(self, t: int) -> Vec2:
        if t > self.lasttime or t == -1:
            if t > 0:
                self.lasttime = t
            self.update(t)
        last = self.last
        return vector(last.x, last.y)  # Vec2(last.x, last.y)

    def update(self, t: int) -> None:
        """Recompute ``self.last`` for time stamp ``t`` (called only when the cache is stale)."""
        raise NotImplementedError


class BooleanNode(Node):
    """A node whose value is a boolean; ``int_value`` is 1 or 0 (used by i_Merge_ba)."""

    __slots__ = ()

    def value(self, t: int) -> bool:
        raise NotImplementedError

    def int_value(self, t: int) -> int:
        """1 if ``value(t)`` holds, else 0."""
        return 1 if self.value(t) else 0


class IntNode(Node):
    """A node whose value is an integer (a state number, a selector)."""

    __slots__ = ()

    def value(self, t: int) -> int:
        raise NotImplementedError


class VectorArrayNode(Node):
    """A node whose value is a list of vectors (teammates, opponents, obstacles)."""

    __slots__ = ()

    def value(self, t: int) -> list[Vec2]:
        raise NotImplementedError


def empty_slots() -> list[Node | None]:
    """A fresh ``embedded`` array: MAX_EMBEDDED empty slots."""
    return [None] * MAX_EMBEDDED
