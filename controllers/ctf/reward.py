"""``d_ForageReward_bbbb``: the CTF teams' reward node (a Clay node of the CTF domain directory).

Value 1 at a step where the robot has just let go of a red (or blue) object while it was, at this
step or the previous evaluation, close to the red (blue) bin; −1 otherwise. The four children are
(close to red bin, holding red, close to blue bin, holding blue); red is evaluated first, blue can
only turn the value to 1. Cached like Clay's double nodes: fresh iff ``t > lasttime or t == −1``,
``lasttime`` advancing only for ``t > 0`` (so at t = 0 the initial −1 is returned unevaluated).
"""

from __future__ import annotations

from tbsim.controllers.clay.node import BooleanNode, Node


class d_ForageReward_bbbb(Node):
    """1.0 when a held object was just dropped near its bin, else −1.0."""

    __slots__ = ("embedded", "last_holding_r", "last_close_r", "last_holding_b", "last_close_b",
                 "last_val", "lasttime")

    def __init__(self, cr: BooleanNode, hr: BooleanNode, cb: BooleanNode, hb: BooleanNode) -> None:
        self.embedded = (cr, hr, cb, hb)
        self.last_holding_r = False
        self.last_close_r = False
        self.last_holding_b = False
        self.last_close_b = False
        self.last_val = -1.0
        self.lasttime = 0

    def value(self, t: int) -> float:
        if t > self.lasttime or t == -1:
            if t > 0:
                self.lasttime = t
            cr, hr, cb, hb = self.embedded
            close = cr.value(t)
            holding = hr.value(t)
            if self.last_holding_r and not holding and (self.last_close_r or close):
                self.last_val = 1.0
            else:
                self.last_val = -1.0
            self.last_close_r = close
            self.last_holding_r = holding
            close = cb.value(t)
            holding = hb.value(t)
            if self.last_holding_b and not holding and (self.last_close_b or close):
                self.last_val = 1.0
            self.last_close_b = close
            self.last_holding_b = holding
        return self.last_val
