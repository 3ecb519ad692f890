"""The math library the simulation computes angles with: ``fast`` (the C library) or ``exact``.

Java's ``Math.atan2``/``acos`` (and, with the reference runs' JVM flags, ``sin``/``cos``) are the
fdlibm algorithms; Python's :mod:`math` differs from them by one ulp in a few per cent of
arguments, enough to change a SoccerBots game (spec §0.5). ``exact`` uses tbsim's own fdlibm port
(:mod:`tbsim.jmath.fdlibm`), bit-identical to Java's StrictMath; ``fast`` uses :mod:`math`.

Simulation code calls the functions through this module (``jm.atan2(y, x)``) so that
:func:`use` can switch them for the whole process. The kernel calls :func:`use` when it builds a
world; one process runs one mode at a time.
"""

from __future__ import annotations

import math as _math
import sys

MODES = ("fast", "exact")

sin = _math.sin
cos = _math.cos
tan = _math.tan
atan = _math.atan
atan2 = _math.atan2
acos = _math.acos
asin = _math.asin
log = _math.log
sqrt = _math.sqrt  # correctly rounded in both languages; here for symmetry

_mode = "fast"


def use(mode: str) -> None:
    """Select the math library for the whole process: ``"fast"`` or ``"exact"``."""
    global sin, cos, tan, atan, atan2, acos, asin, log, _mode
    if mode == "fast":
        sin, cos, atan2, acos, log = _math.sin, _math.cos, _math.atan2, _math.acos, _math.log
        tan, atan, asin = _math.tan, _math.atan, _math.asin
    elif mode == "exact":
        from tbsim.jmath import fdlibm

        sin, cos, atan2, acos, log = fdlibm.sin, fdlibm.cos, fdlibm.atan2, fdlibm.acos, fdlibm.log
        tan, atan, asin = fdlibm.tan, fdlibm.atan, fdlibm.asin
    else:
        raise ValueError(f"unknown math mode {mode!r}; choose one of {', '.join(MODES)}")
    _mode = mode
    _set_compiled_exact(mode == "exact")


def _set_compiled_exact(exact: bool) -> None:
    """Tell compiled modules (``cjm.pxd``) whether their trig calls may run the C fdlibm directly:
    only in the exact mode, and only when that self-tested extension is the fdlibm in use. The flag
    lives in ``_cfdlibm``, so it can only be on once that is imported; nothing is imported here."""
    cfdlibm = sys.modules.get("tbsim.jmath._cfdlibm")
    if cfdlibm is None:
        return
    fdlibm = sys.modules.get("tbsim.jmath.fdlibm")
    cfdlibm._set_exact(exact and fdlibm is not None and fdlibm.IMPLEMENTATION == "compiled")


def mode() -> str:
    """The math mode in force."""
    return _mode


def implementation() -> str:
    """Which fdlibm the exact mode runs: ``"compiled"`` (the extension built at install) or ``"python"``.

    Importing :mod:`tbsim.jmath.fdlibm` decides it; reports and benchmarks print it.
    """
    from tbsim.jmath import fdlibm

    return fdlibm.IMPLEMENTATION
