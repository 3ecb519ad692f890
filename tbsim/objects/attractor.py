"""Things to forage: ``AttractorSim`` and its plain variants (forage spec §2.1–2.3).

An attractor is a small static disc that robots push, pick up and put down. It is not an
obstacle. Its closest point and its centre are both the vector to its **centre** (radius
ignored), or (99999999, 0) while a robot holds it, which hides it from vision, grippers and
pushing. A put-down places it at the robot's gripper point and retires it: its vision class
becomes −1 (``AttractorPermSim``: only within 1 m of the origin).

TeamBots prints ``picked up`` / ``put down`` on standard output; tbsim records both in the world's
:class:`~tbsim.objects.ledger.ForageLedger` (reported with the trial result) and logs them at
INFO level on the ``tbsim.objects`` logger.

Each attractor owns ``rando = java.util.Random(seed)`` seeded with its loader seed, as in the
original (which never uses it; :class:`~tbsim.objects.squiggle.SquiggleBallSim` does in tbsim).
"""

from __future__ import annotations

import logging
from math import sqrt
from typing import TYPE_CHECKING, Any

from tbsim.geometry.vec2 import Vec2
from tbsim.jrandom import JavaRandom
from tbsim.objects.base import FAR, SimulatedObject
from tbsim.objects.ledger import ForageLedger

if TYPE_CHECKING:
    from tbsim.kernel.world import World

log = logging.getLogger("tbsim.objects")

RED = 0xFF0000


class AttractorSim(SimulatedObject):
    """A pushable, pickupable disc (``EDU.gatech.cc.is.simulation.AttractorSim``)."""

    #: reads no dictionary / --set option (see tbsim.plugins.options)
    declared_options = ()

    is_pushable = True
    is_pickupable = True
    java_name = "EDU.gatech.cc.is.simulation.AttractorSim"
    #: closest point and centre are both the vector to (x, y), or "far away" while held
    closest_is_center = True
    center_rule = True

    picked_up = False
    deposited = False
    #: drawing bounds; TeamBots' GUI overwrote them on every draw, tbsim never does (so the
    #: physics is always the headless one)
    left = -10.0
    right = 10.0
    bottom = -10.0
    top = 10.0
    holder: Any = None
    ledger: ForageLedger | None = None
    _reports = False

    def __init__(self) -> None:
        """TeamBots' defaults before ``init`` (instance fields, which the compiled base types)."""
        super().__init__()
        self.radius = 0.1
        self.fg = RED
        self.bg = RED
        self.id = 0

    def init(self, x, y, theta, radius, fg, bg, vision_class, id, seed):  # type: ignore[no-untyped-def]
        super().init(x, y, theta, radius, fg, bg, vision_class, id, seed)
        self.picked_up = False
        self.deposited = False
        self.holder = None
        self.rando = JavaRandom(seed)

    def bind(self, world: "World") -> None:
        """Join the world's ledger of pick-ups and put-downs."""
        self.ledger, self._reports = ForageLedger.of(world, self)

    # -- geometry ----------------------------------------------------------------------------
    def closest_point(self, fx: float, fy: float) -> Vec2:
        if self.picked_up:
            return Vec2(FAR, 0.0)
        v = Vec2(self.x, self.y)
        v.sub(Vec2(fx, fy))
        return v

    def closest_dist(self, fx: float, fy: float) -> float:
        if self.picked_up:
            return FAR
        dx = self.x - fx
        dy = self.y - fy
        return sqrt(dx * dx + dy * dy)

    get_center = closest_point
    center_dist = closest_dist

    # -- interaction -------------------------------------------------------------------------
    def push(self, d: Vec2, v: Vec2) -> None:
        """Move by ``d``; the velocity is ignored."""
        self.x = self.x + d.x
        self.y = self.y + d.y

    def pick_up(self, holder: object) -> None:
        self.picked_up = True
        self.holder = holder
        log.info("picked up")
        if self.ledger is not None:
            self.ledger.record("pick_up", self, holder, self.x, self.y)

    def put_down(self, x: float, y: float) -> None:
        """Place at (x, y) and leave play: invisible to vision and grippers for good."""
        self.picked_up = False
        self.deposited = True
        self.vision_class = -1
        self.x = x
        self.y = y
        log.info("put down")
        self._note_put_down(True)

    def _note_put_down(self, retired: bool) -> None:
        holder, self.holder = self.holder, None
        if self.ledger is not None:
            self.ledger.record("put_down", self, holder, self.x, self.y, retired)

    def report(self) -> dict[str, Any]:
        """The world's forage outcome (reported once, by the ledger's first member)."""
        if self._reports and self.ledger is not None:
            return {"forage": self.ledger.report()}
        return {}

    # -- drawing -----------------------------------------------------------------------------
    def draw(self, canvas) -> None:  # type: ignore[no-untyped-def]
        if not self.picked_up:
            self.draw_at(canvas, self.x, self.y)

    def draw_at(self, canvas, x: float, y: float) -> None:  # type: ignore[no-untyped-def]
        """Draw the object centred at (x, y) (robots draw what they carry at the gripper)."""
        canvas.circle(x, y, self.radius, self.fg, self.fg)


class AttractorPermSim(AttractorSim):
    """An attractor that leaves play only when put down within 1 m of the origin (§2.2).

    Its put-down prints nothing in TeamBots (its pick-up does print ``picked up``).
    """

    java_name = "EDU.gatech.cc.is.simulation.AttractorPermSim"

    def put_down(self, x: float, y: float) -> None:
        self.picked_up = False
        self.x = x
        self.y = y
        retired = sqrt(x * x + y * y) <= 1.0
        if retired:
            self.vision_class = -1
            self.deposited = True
        self._note_put_down(retired)


class AttractorFlagSim(AttractorSim):
    """Capture-the-flag's flag: an ``AttractorSim`` drawn as a flag on a pole (§2.3)."""

    java_name = "EDU.gatech.cc.is.simulation.AttractorFlagSim"

    def draw_at(self, canvas, x: float, y: float) -> None:  # type: ignore[no-untyped-def]
        r = self.radius
        pole = r / 8.0
        canvas.rect(x, y - r, x + pole, y + r, self.fg, self.fg)
        canvas.rect(x + pole, y + r - r / 2.0, x + pole + r / 2.0, y + r, self.fg, self.fg)


class AttractorPersonSim(AttractorPermSim):
    """A person to rescue (Roads domain): an ``AttractorPermSim`` (simulator spec §7.2)."""

    java_name = "EDU.cmu.cs.coral.simulation.AttractorPersonSim"
    #: the original's drawing radius constant
    DRAW_RADIUS = 1.0

    def draw_at(self, canvas, x: float, y: float) -> None:  # type: ignore[no-untyped-def]
        canvas.circle(x, y, max(self.radius, self.DRAW_RADIUS), self.fg, self.bg)


class AttractorHurtPersonSim(AttractorPersonSim):
    """A hurt person to rescue (Roads domain); behaves as :class:`AttractorPersonSim`."""

    java_name = "EDU.cmu.cs.coral.simulation.AttractorHurtPersonSim"
