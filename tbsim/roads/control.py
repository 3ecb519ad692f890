"""``ControlSystemRescueVan``: the base class of control systems that drive a RescueVanSim."""

from __future__ import annotations

from tbsim.kernel.control import ControlSystem


class ControlSystemRescueVan(ControlSystem):
    """Base class for control systems of ``RescueVan`` robots (the loader checks the robot type)."""

    robot_kind = "RescueVan"
