"""Built-in plugin: the forage robots, the forage objects, walls, terrain, landmarks, and the bare N150
control-system base classes (legal in a .dsc; they drive nothing); the text summary of a forage
trial for ``tbsim run``.

Registered under their fully qualified Java names with the bare class names as aliases, exactly as
a third-party plugin registers its classes.
"""

from __future__ import annotations

from tbsim.forage.control import ControlSystemMFN150, ControlSystemSN150
from tbsim.plugins import hookimpl, lazy

_SIM = "EDU.gatech.cc.is.simulation."
_CORAL = "EDU.cmu.cs.coral.simulation."
_ROBOT = "EDU.gatech.cc.is.abstractrobot."

#: Java name → the class (``module:Class``, imported when a scene first uses it; each class's
#: ``java_name`` is its registered name, as tests/plugins checks).
OBJECTS = {
    _SIM + "AttractorSim": "tbsim.objects.attractor:AttractorSim",
    _SIM + "AttractorPermSim": "tbsim.objects.attractor:AttractorPermSim",
    _SIM + "AttractorFlagSim": "tbsim.objects.attractor:AttractorFlagSim",
    _CORAL + "AttractorPersonSim": "tbsim.objects.attractor:AttractorPersonSim",
    _CORAL + "AttractorHurtPersonSim": "tbsim.objects.attractor:AttractorHurtPersonSim",
    _SIM + "BinSim": "tbsim.objects.bin:BinSim",
    _SIM + "SquiggleBallSim": "tbsim.objects.squiggle:SquiggleBallSim",
    _CORAL + "PolygonObstacleSim": "tbsim.objects.polygon:PolygonObstacleSim",
    _CORAL + "LinearObstacleSim": "tbsim.objects.linear:LinearObstacleSim",
    _CORAL + "LineSim": "tbsim.objects.linear:LineSim",
    _CORAL + "TerrainSim": "tbsim.objects.terrain:TerrainSim",
    _CORAL + "RoadSim": "tbsim.objects.terrain:RoadSim",
    _CORAL + "HighwaySim": "tbsim.objects.terrain:HighwaySim",
    _CORAL + "SlowTerrainSim": "tbsim.objects.terrain:SlowTerrainSim",
    _CORAL + "ImpassableTerrainSim": "tbsim.objects.terrain:ImpassableTerrainSim",
    _CORAL + "LandmarkSim": "tbsim.objects.landmark:LandmarkSim",
    _CORAL + "ColorTransitionSim": "tbsim.objects.landmark:ColorTransitionSim",
}
ROBOTS = {
    _ROBOT + "SimpleN150Sim": "tbsim.forage.robot:SimpleN150Sim",
    _ROBOT + "MultiForageN150Sim": "tbsim.forage.robot:MultiForageN150Sim",
}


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
    for kind, table in (("object", OBJECTS), ("robot", ROBOTS)):
        for name, target in table.items():
            register(kind, name, lazy(target), aliases=(_short(name),))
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
