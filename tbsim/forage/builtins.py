"""Built-in plugin: the forage robots, the forage objects, walls, terrain, landmarks, and the bare N150
control-system base classes (legal in a .dsc; they drive nothing); the text summary of a forage
trial for ``tbsim run``.

Registered under their fully qualified Java names with the bare class names as aliases, exactly as
a third-party plugin registers its classes.
"""

from __future__ import annotations

from tbsim.forage.control import ControlSystemMFN150, ControlSystemSN150
from tbsim.forage.robot import MultiForageN150Sim, SimpleN150Sim
from tbsim.objects.attractor import (
    AttractorFlagSim,
    AttractorHurtPersonSim,
    AttractorPermSim,
    AttractorPersonSim,
    AttractorSim,
)
from tbsim.objects.bin import BinSim
from tbsim.objects.landmark import ColorTransitionSim, LandmarkSim
from tbsim.objects.linear import LinearObstacleSim, LineSim
from tbsim.objects.polygon import PolygonObstacleSim
from tbsim.objects.squiggle import SquiggleBallSim
from tbsim.objects.terrain import (
    HighwaySim,
    ImpassableTerrainSim,
    RoadSim,
    SlowTerrainSim,
    TerrainSim,
)
from tbsim.plugins import hookimpl

OBJECTS = (
    AttractorSim,
    AttractorPermSim,
    AttractorFlagSim,
    AttractorPersonSim,
    AttractorHurtPersonSim,
    BinSim,
    SquiggleBallSim,
    PolygonObstacleSim,
    LinearObstacleSim,
    LineSim,
    TerrainSim,
    RoadSim,
    HighwaySim,
    SlowTerrainSim,
    ImpassableTerrainSim,
    LandmarkSim,
    ColorTransitionSim,
)
ROBOTS = (SimpleN150Sim, MultiForageN150Sim)


class IdleMFN150(ControlSystemMFN150):
    """The bare ``ControlSystemMFN150``: every step returns OK and commands nothing."""

    #: reads no dictionary / --set option (see tbsim.plugins.options)
    declared_options = ()


class IdleSN150(ControlSystemSN150):
    """The bare ``ControlSystemSN150``."""

    #: reads no dictionary / --set option (see tbsim.plugins.options)
    declared_options = ()


def _short(name: str) -> str:
    return name.rsplit(".", 1)[-1]


@hookimpl
def tbsim_register(register):  # type: ignore[no-untyped-def]
    for cls in OBJECTS:
        register("object", cls.java_name, cls, aliases=(_short(cls.java_name),))
    for cls in ROBOTS:
        register("robot", cls.java_name, cls, aliases=(_short(cls.java_name),))
    for name, cls in (
        ("EDU.gatech.cc.is.abstractrobot.ControlSystemMFN150", IdleMFN150),
        ("EDU.gatech.cc.is.abstractrobot.ControlSystemSN150", IdleSN150),
    ):
        register("control", name, cls, aliases=(_short(name),))


@hookimpl
def tbsim_report_lines(report):  # type: ignore[no-untyped-def]
    """What was picked up, delivered and left, per object class (the attractors' ledger)."""
    forage = report.get("forage")
    if not forage:
        return None

    def counts(kind: str) -> str:
        items = forage.get(kind) or {}
        total = sum(items.values())
        detail = ", ".join(f"{n} {c}" for c, n in sorted(items.items()))
        return f"{total}" + (f" ({detail})" if detail else "")

    return [f"picked up {counts('picked_up')}; delivered {counts('delivered')}; "
            f"remaining {counts('remaining')}"]
