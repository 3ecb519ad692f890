"""The capture-the-flag control systems, registered as a tbsim plugin.

Registered under the domain directory (``CTF.capturered`` ...), with the bare class names as
aliases, as the forage teams are (see :mod:`tbsim.controllers.forage.stock`).
"""

from __future__ import annotations

from tbsim.plugins import hookimpl, lazy

#: registered name → (its control-system class, imported when first used; aliases)
CTF_TEAMS = {
    "CTF.capturered": ("tbsim.controllers.ctf.capture:CaptureRed", ("capturered",)),
    "CTF.captureblue": ("tbsim.controllers.ctf.capture:CaptureBlue", ("captureblue",)),
    "CTF.harrassblue": ("tbsim.controllers.ctf.capture:HarrassBlue", ("harrassblue",)),
}


@hookimpl
def tbsim_register(register):  # type: ignore[no-untyped-def]
    """Register the CTF teams as ``control`` factories."""
    for name, (target, aliases) in CTF_TEAMS.items():
        register("control", name, lazy(target), aliases=aliases)
