"""Built-in plugin: the Cye robot, the CyeSoccer balls and the bare Cye control-system base class,
and the text lines of their report.

Registered under their fully qualified Java names with the bare class names as aliases; the balls
are default-package classes of the CyeSoccer domain, so their bare names are their Java names.
"""

from __future__ import annotations

from typing import Any

from tbsim.plugins import hookimpl, lazy

#: Java name → the class (``module:Class``, imported when a scene first uses it)
ROBOTS = {"EDU.cmu.cs.coral.abstractrobot.SimpleCyeSim": "tbsim.cye.robot:SimpleCyeSim"}
OBJECTS = {"CyeBallSim": "tbsim.cye.ball:CyeBallSim", "CyeBallNoiseSim": "tbsim.cye.ball:CyeBallNoiseSim"}
CONTROL_BASE = "EDU.cmu.cs.coral.abstractrobot.ControlSystemCye"


def _short(name: str) -> str:
    return name.rsplit(".", 1)[-1]


@hookimpl
def tbsim_register(register):  # type: ignore[no-untyped-def]
    for name, target in ROBOTS.items():
        register("robot", name, lazy(target), aliases=(_short(name),))
    for name, target in OBJECTS.items():
        register("object", name, lazy(target))
    register("control", CONTROL_BASE, lazy("tbsim.cye.control:IdleCye"), aliases=(_short(CONTROL_BASE),))


@hookimpl
def tbsim_report_lines(report: dict[str, Any]) -> list[str] | None:
    """One line per Cye robot (where it ended, refused moves) and per Cye ball (where it ended,
    pushes, shot-clock resets); None when the report has no Cye part."""
    lines = []
    for r in report.get("cye_robots", ()):
        lines.append(
            f"Cye {r['id']}: at ({r['x']:.3f}, {r['y']:.3f}) heading {r['heading']:.3f} rad, "
            f"{r['blocked_steps']} moves refused"
        )
    for b in report.get("cye_balls", ()):
        lines.append(
            f"ball {b['id']}: at ({b['x']:.3f}, {b['y']:.3f}), pushed {b['pushes']} times by robots "
            f"and {b.get('ball_hits', 0)} by balls, {b['shot_clock_resets']} shot-clock resets"
        )
    return lines or None
