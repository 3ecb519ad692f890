"""The capture-the-flag control systems, registered as a tbsim plugin.

Registered under the domain directory (``CTF.capturered`` ...), with the bare class names as
aliases, as the forage teams are (see :mod:`tbsim.controllers.forage.stock`).
"""

from __future__ import annotations

from tbsim.controllers.ctf.capture import CaptureBlue, CaptureRed, HarrassBlue
from tbsim.plugins import hookimpl

#: registered name → (control-system class, aliases)
CTF_TEAMS = {
    "CTF.capturered": (CaptureRed, ("capturered",)),
    "CTF.captureblue": (CaptureBlue, ("captureblue",)),
    "CTF.harrassblue": (HarrassBlue, ("harrassblue",)),
}


@hookimpl
def tbsim_register(register):  # type: ignore[no-untyped-def]
    """Register the CTF teams as ``control`` factories."""
    for name, (cls, aliases) in CTF_TEAMS.items():
        register("control", name, cls, aliases=aliases)
