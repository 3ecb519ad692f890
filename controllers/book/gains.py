"""``Domains/Book/GainsDemo`` and ``GainsDemo2``: the Walls SchemaDemo with adjustable gains.

In TeamBots each trial opens a *ParamBox* window with sliders for the three gains
(move-to-goal 1.0, noise 0.2, avoid-obstacles 0.8), the buttons start / stop / reset and, for
GainsDemo2, the combination operator ("vector sum" or "winner-take-all"). Every step the control
system reads the window: a gain that changed rebuilds the schema graph (once per changed gain,
which also restarts the noise schema), "stop" zeroes the speed, "reset" puts the robot back at
(0, 0) every step and stops it.

**Headless difference.** A headless run has no window (headless TeamBots fails with a
``HeadlessException`` when it opens it, and its robot never moves). tbsim reads the window's
values from the options instead (the .dsc ``dictionary`` or ``--set``): ``mtggain``,
``noisegain``, ``avoidgain`` (numbers), ``button`` (``start``, ``stop`` or ``reset``; default
``start``, as if the user pressed start at once) and, for GainsDemo2, ``operator`` (``vector sum``
by default; any other value is winner-take-all, as in the original).
"""

from __future__ import annotations

from tbsim.controllers.walls.schemademo import AVOID_GAIN, MTG_GAIN, NOISE_GAIN, SchemaDemo
from tbsim.geometry.vec2 import Vec2
from tbsim.plugins.options import Option

BUTTONS = ("start", "stop", "reset")
VECTOR_SUM = "vector sum"


class ParamBox:
    """The values a user leaves in the gains window, read from the control system's options."""

    def __init__(self, options: dict[str, str]) -> None:
        self.mtggain = float(options.get("mtggain", MTG_GAIN))
        self.noisegain = float(options.get("noisegain", NOISE_GAIN))
        self.avoidgain = float(options.get("avoidgain", AVOID_GAIN))
        self.lastbutton = str(options.get("button", "start"))
        if self.lastbutton not in BUTTONS:
            raise ValueError(f"button must be one of {', '.join(BUTTONS)}, not {self.lastbutton!r}")
        self.operator = str(options.get("operator", VECTOR_SUM))


class GainsDemo(SchemaDemo):
    """SchemaDemo whose gains, and start/stop/reset, come from a :class:`ParamBox`."""

    #: the window's values, read from the options (``float()`` reads the gains)
    declared_options = (
        Option("mtggain", "number", MTG_GAIN, "move-to-goal gain"),
        Option("noisegain", "number", NOISE_GAIN, "noise gain"),
        Option("avoidgain", "number", AVOID_GAIN, "avoid-obstacles gain"),
        Option("button", "text", "start", "the last button pressed", choices=BUTTONS),
    )

    pb: ParamBox | None = None

    def configure(self) -> None:
        self.build()

    def trial_start(self) -> None:
        """TeamBots opens a new window here; tbsim reads its values from the options."""
        self.pb = ParamBox(self.options)

    def read_box(self) -> str:
        """Take the window's values as TeamBots' takeStep does; returns the effective button."""
        pb = self.pb
        if pb is None:
            return "stop"
        but = pb.lastbutton
        if but == "reset":
            self.robot.reset_position(Vec2(0.0, 0.0))
            but = "stop"
        for name in ("mtggain", "noisegain", "avoidgain"):
            new = getattr(pb, name)
            if new != getattr(self, name):
                setattr(self, name, new)
                self.build()
        return but

    def step(self) -> int:
        return self.drive(stop=self.read_box() == "stop")


class GainsDemo2(GainsDemo):
    """GainsDemo with a choice of operator: vector sum or winner-take-all."""

    declared_options = GainsDemo.declared_options + (
        Option("operator", "text", VECTOR_SUM, "'vector sum'; any other value is winner-take-all"),
    )

    def read_box(self) -> str:
        but = super().read_box()
        if self.pb is not None:
            vecsum = self.pb.operator == VECTOR_SUM
            if vecsum != self.vecsum:
                self.vecsum = vecsum
                self.build()
        return but
