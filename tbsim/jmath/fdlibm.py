"""Java StrictMath's transcendental functions, bit for bit: Sun fdlibm 5.3, compiled or in Python.

Java's ``Math.atan2``/``acos`` are always fdlibm, ``Math.sin``/``cos`` are fdlibm in the reference
runs (spec §0.5, stock-teams §2), and ``Random.nextGaussian`` uses StrictMath.log. Python's
:mod:`math` differs from these by one ulp in a few per cent of arguments, which changes whole
games; these functions do not (they match all of ``spec/fdlibm-vectors.txt``, and tan/atan all of
``tests/jmath/data/tan-atan-vectors.txt``).

Exported: :func:`sin`, :func:`cos`, :func:`tan`, :func:`atan`, :func:`atan2` (y, x), :func:`acos`,
:func:`asin`, :func:`log`, each float -> float. They are the compiled extension (``_cfdlibm.c``, built by
``pip install``, loaded by :mod:`tbsim.jmath._selftest` only after it reproduces known Java results
bit for bit) when it is installed, else the pure-Python port (:mod:`tbsim.jmath.fdlibm_py`); the
two give the same bits, the compiled one about ten times faster. :data:`IMPLEMENTATION` says which
is in use (``"compiled"`` or ``"python"``); ``TBSIM_PURE_PYTHON=1`` (or ``TBSIM_NO_COMPILED_MATH=1``,
for fdlibm alone) forces Python. NaN results carry the
bits the same operations give in C on this machine (on x86-64 the default NaN has its sign bit set,
as in the Java reference vectors).

The algorithms and coefficients are those of fdlibm 5.3, Copyright (C) 1993 by Sun Microsystems,
Inc.: "Developed at SunSoft, a Sun Microsystems, Inc. business. Permission to use, copy, modify,
and distribute this software is freely granted, provided that this notice is preserved."
"""

from __future__ import annotations

from collections.abc import Callable

from tbsim.jmath import _selftest

sin: Callable[[float], float]
cos: Callable[[float], float]
tan: Callable[[float], float]
atan: Callable[[float], float]
atan2: Callable[[float, float], float]
acos: Callable[[float], float]
asin: Callable[[float], float]
log: Callable[[float], float]

_compiled = _selftest.load_compiled()
if _compiled is not None:
    sin, cos, tan, atan = _compiled.sin, _compiled.cos, _compiled.tan, _compiled.atan
    atan2, acos, log = _compiled.atan2, _compiled.acos, _compiled.log
    IMPLEMENTATION = "compiled"
else:
    from tbsim.jmath.fdlibm_py import acos, atan, atan2, cos, log, sin, tan

    IMPLEMENTATION = "python"

# asin has no compiled twin: only one stock team calls it, rarely.
from tbsim.jmath.fdlibm_py import asin  # noqa: E402

__all__ = ["IMPLEMENTATION", "acos", "asin", "atan", "atan2", "cos", "log", "sin", "tan"]
