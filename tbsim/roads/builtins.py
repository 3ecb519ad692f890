"""Built-in plugin: the Roads domain's RescueVanSim and the bare ``ControlSystemRescueVan``, and
the text lines of its report.

Registered under their fully qualified Java names with the bare class names as aliases.
"""

from __future__ import annotations

from typing import Any

from tbsim.plugins import hookimpl, lazy

JAVA_ROBOT = "EDU.gatech.cc.is.abstractrobot.RescueVanSim"
JAVA_CONTROL = "EDU.gatech.cc.is.abstractrobot.ControlSystemRescueVan"


@hookimpl
def tbsim_register(register):  # type: ignore[no-untyped-def]
    register("robot", JAVA_ROBOT, lazy("tbsim.roads.van:RescueVanSim"), aliases=("RescueVanSim",))
    register("control", JAVA_CONTROL, lazy("tbsim.roads.control:ControlSystemRescueVan"),
             aliases=("ControlSystemRescueVan",))


@hookimpl
def tbsim_report_lines(report: dict[str, Any]) -> list[str] | None:
    """One line per rescue van: where it ended, how far it drove, its terrain factor and load."""
    vans = report.get("rescue_vans")
    if not vans:
        return None
    lines = []
    for v in vans:
        state = "stuck on impassable terrain" if v["stuck"] else f"speed factor {v['traversability']:g}"
        lines.append(f"  rescue van {v['id']}: at ({v['x']:.1f}, {v['y']:.1f}) heading "
                     f"{v['heading']:.3f} rad, drove {v['distance_m']:.1f} m, {state}, "
                     f"carrying {v['loaded']}")
    return lines
