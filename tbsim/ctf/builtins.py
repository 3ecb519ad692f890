"""Built-in plugin: the capture-the-flag robot, its bare control-system base class, and the
domain's text summary for ``tbsim run``.

Registered under the fully qualified Java names with the bare class names as aliases.
"""

from __future__ import annotations

from tbsim.ctf.control import ControlSystemCapture
from tbsim.ctf.score import report_lines
from tbsim.plugins import hookimpl, lazy

#: the robot's Java name (``CaptureSim.java_name``; its module is imported when a scene uses it)
ROBOT = "EDU.gatech.cc.is.abstractrobot.CaptureSim"


class IdleCapture(ControlSystemCapture):
    """The bare ``ControlSystemCapture``: every step returns OK and commands nothing."""

    #: reads no dictionary / --set option (see tbsim.plugins.options)
    declared_options = ()


@hookimpl
def tbsim_register(register):  # type: ignore[no-untyped-def]
    register("robot", ROBOT, lazy("tbsim.ctf.robot:CaptureSim"), aliases=("CaptureSim",))
    register("control", ControlSystemCapture.java_name, IdleCapture,
             aliases=("ControlSystemCapture",))


@hookimpl
def tbsim_report_lines(report):  # type: ignore[no-untyped-def]
    """The trial's capture-the-flag score, one line per team (None without a ``ctf`` report)."""
    return report_lines(report)
