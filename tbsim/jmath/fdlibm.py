"""Java StrictMath's transcendental functions, bit for bit: a pure-Python port of Sun fdlibm 5.3.

Java's ``Math.atan2``/``acos`` are always fdlibm, ``Math.sin``/``cos`` are fdlibm in the reference
runs (spec §0.5, stock-teams §2), and ``Random.nextGaussian`` uses StrictMath.log. Python's
:mod:`math` differs from these by one ulp in a few per cent of arguments, which changes whole
games; these functions do not (they match all of ``spec/fdlibm-vectors.txt``, and tan/atan all of
``tests/jmath/data/tan-atan-vectors.txt``).

Exported: :func:`sin`, :func:`cos`, :func:`tan`, :func:`atan`, :func:`atan2` (y, x), :func:`acos`,
:func:`log`, each float -> float. NaN results carry the bits the same operations give in C on this
machine (on x86-64 the default NaN has its sign bit set, as in the Java reference vectors).

The algorithms and coefficients are those of fdlibm 5.3, Copyright (C) 1993 by Sun Microsystems,
Inc.: "Developed at SunSoft, a Sun Microsystems, Inc. business. Permission to use, copy, modify,
and distribute this software is freely granted, provided that this notice is preserved."
"""

from __future__ import annotations

from tbsim.jmath._inverse import acos, atan, atan2
from tbsim.jmath._log import log
from tbsim.jmath._tan import tan
from tbsim.jmath._trig import cos, sin

__all__ = ["sin", "cos", "tan", "atan", "atan2", "acos", "log"]
