"""``ControlSystemNetNode``: the base class of network-node control systems (``NetNode`` robots)."""

from __future__ import annotations

from tbsim.kernel.control import ControlSystem


class ControlSystemNetNode(ControlSystem):
    """Base class for control systems of ``NetNode`` robots (:class:`~.robot.NetNodeSim`)."""

    robot_kind = "NetNode"
    java_name = "EDU.cmu.cs.coral.abstractrobot.ControlSystemNetNode"
