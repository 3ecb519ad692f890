"""Clay logic nodes of the stock forage teams (forage spec §4): boolean tests, memory (persist,
watchdog), the finite-state machine and the integer selector.

Split from :mod:`.forage` (the perception and vector-list nodes); the caching classes are the
ones described there.
"""

from __future__ import annotations

import logging

from tbsim.controllers.clay.node import MAX_EMBEDDED, BooleanNode, IntNode, Node, VectorNode

log = logging.getLogger("tbsim.controllers.clay")

#: slots of i_FSA_ba's trigger tables
FSA_SLOTS = 50


class _CachedBoolean(BooleanNode):
    """A boolean node with the C0 cache (initially false)."""

    __slots__ = ("lasttime", "val")

    def __init__(self) -> None:
        self.lasttime = 0
        self.val = False

    def value(self, t: int) -> bool:
        if t > self.lasttime or t == -1:
            if t > 0:
                self.lasttime = t
            self.val = self.compute(t)
        return self.val

    def compute(self, t: int) -> bool:
        raise NotImplementedError


class b_NonZero_v(_CachedBoolean):
    """True when a vector's length is not 0."""

    __slots__ = ("node",)

    def __init__(self, node: VectorNode) -> None:
        super().__init__()
        self.node = node

    def compute(self, t: int) -> bool:
        return self.node.value(t).r != 0


class b_Not_s(_CachedBoolean):
    """Negation of a scalar node's boolean value."""

    __slots__ = ("node",)

    def __init__(self, node: Node) -> None:
        super().__init__()
        self.node = node

    def compute(self, t: int) -> bool:
        return not self.node.value(t)


class b_Equal_i(_CachedBoolean):
    """True when an integer node equals ``k``."""

    __slots__ = ("k", "node")

    def __init__(self, k: int, node: IntNode) -> None:
        super().__init__()
        self.k = k
        self.node = node

    def compute(self, t: int) -> bool:
        return self.node.value(t) == self.k


class b_NonNegative_s(_CachedBoolean):
    """True when a scalar node's value is ≥ 0."""

    __slots__ = ("node",)

    def __init__(self, node: Node) -> None:
        super().__init__()
        self.node = node

    def compute(self, t: int) -> bool:
        return self.node.value(t) >= 0  # type: ignore[operator]


class b_Close_vv(_CachedBoolean):
    """True when two points are strictly closer than ``r``."""

    __slots__ = ("r", "a", "b")

    def __init__(self, r: float, a: VectorNode, b: VectorNode) -> None:
        super().__init__()
        self.r = r
        self.a = a
        self.b = b

    def compute(self, t: int) -> bool:
        t1 = self.a.value(t)
        t2 = self.b.value(t)
        t1.sub(t2)
        return abs(t1.r) < self.r


class b_Persist_s(_CachedBoolean):
    """True while its input was true within the last ``t_s`` seconds."""

    __slots__ = ("timeout", "last_true", "node")

    def __init__(self, t_s: float, node: Node) -> None:
        super().__init__()
        self.timeout = abs(int(t_s * 1000))
        self.last_true = -self.timeout
        self.node = node

    def compute(self, t: int) -> bool:
        if self.node.value(t):
            self.last_true = t
        return t - self.last_true <= self.timeout


class b_WatchDog_s(_CachedBoolean):
    """Fires for ``p_s`` seconds when its input stayed false for more than ``t_s`` seconds."""

    __slots__ = ("trigger", "period", "last_touch", "expiration", "triggered", "node")

    def __init__(self, t_s: float, p_s: float, node: Node) -> None:
        super().__init__()
        self.trigger = abs(int(t_s * 1000))
        self.period = abs(int(p_s * 1000))
        self.last_touch = -1
        self.expiration = -1
        self.triggered = False
        self.node = node

    def compute(self, t: int) -> bool:
        if self.triggered:
            if t > self.expiration:
                self.last_touch = t
                self.triggered = False
                self.expiration = -1
                return False
            return True
        if self.node.value(t) or self.last_touch == -1:
            self.last_touch = t
        if t - self.last_touch > self.trigger:
            self.triggered = True
            self.expiration = t + self.period
            return True
        return False


# -- motor schemas --------------------------------------------------------------------------
class i_FSA_ba(IntNode):
    """A finite-state machine: per state, triggers tested in edge order, at most one move per step.

    ``add_edge(state, trigger, next_state)`` appends an edge. Only the current state's triggers
    are evaluated, up to the first true one (later triggers' nodes are not called that step).
    """

    __slots__ = ("state", "triggers", "follow_on", "lasttime")

    def __init__(self) -> None:
        self.state = 0
        self.triggers: list[list[Node | None]] = [[None] * FSA_SLOTS for _ in range(FSA_SLOTS)]
        self.follow_on: list[list[int]] = [[0] * FSA_SLOTS for _ in range(FSA_SLOTS)]
        self.lasttime = -1

    def add_edge(self, state: int, trigger: Node, next_state: int) -> None:
        row = self.triggers[state]
        i = row.index(None)
        row[i] = trigger
        self.follow_on[state][i] = next_state

    def value(self, t: int) -> int:
        if t != self.lasttime or t == -1:
            if t != -1:
                self.lasttime = t
            state = self.state
            row = self.triggers[state]
            i = 0
            while i < FSA_SLOTS and row[i] is not None:
                if row[i].value(t):  # type: ignore[union-attr]
                    self.state = self.follow_on[state][i]
                    break
                i += 1
        return self.state


class d_Select_i(Node):
    """A number chosen by an integer selector from 20 slots (unset slots are 0.0; C0, initially 0.0)."""

    __slots__ = ("selector", "values", "lasttime", "val")

    def __init__(self, selector: IntNode) -> None:
        self.selector = selector
        self.values: list[float] = [0.0] * MAX_EMBEDDED
        self.lasttime = 0
        self.val = 0.0

    def value(self, t: int) -> float:
        if t > self.lasttime or t == -1:
            if t > 0:
                self.lasttime = t
            c = abs(self.selector.value(t))
            if c < MAX_EMBEDDED:
                self.val = self.values[c]
            else:
                log.warning("d_Select_i: illegal selection: %d", c)
        return self.val
