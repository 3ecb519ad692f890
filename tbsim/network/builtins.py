"""Built-in plugin: the network node robot, its bare control-system base class, and the domain's
text summary for ``tbsim run``. Registered under the Java names with the bare aliases."""

from __future__ import annotations

from typing import Any

from tbsim.network.control import ControlSystemNetNode
from tbsim.plugins import hookimpl, lazy

#: the robot's Java name (``NetNodeSim.java_name``; its module is imported when a scene uses it)
ROBOT = "EDU.cmu.cs.coral.abstractrobot.NetNodeSim"


class IdleNetNode(ControlSystemNetNode):
    """The bare ``ControlSystemNetNode``: every step returns OK and sends nothing."""

    #: reads no dictionary / --set option (see tbsim.plugins.options)
    declared_options = ()


@hookimpl
def tbsim_register(register):  # type: ignore[no-untyped-def]
    register("robot", ROBOT, lazy("tbsim.network.robot:NetNodeSim"), aliases=("NetNodeSim",))
    register("control", ControlSystemNetNode.java_name, IdleNetNode,
             aliases=("ControlSystemNetNode",))


def report_lines(report: dict[str, Any]) -> list[str] | None:
    """One line for the whole network, then one per node (None without a ``network`` report)."""
    net = report.get("network")
    if not net:
        return None
    lines = [f"network: {len(net['nodes'])} nodes, {net['sent']} messages sent, "
             f"{net['received']} received"]
    for n in net["nodes"]:
        lines.append(f"  node {n['player']} (id {n['id']}): sent {n['sent']}, received {n['received']}")
    return lines


@hookimpl
def tbsim_report_lines(report):  # type: ignore[no-untyped-def]
    return report_lines(report)
