"""The pure-Python fdlibm port (Java StrictMath bit for bit), whatever :mod:`tbsim.jmath.fdlibm` exports.

:mod:`tbsim.jmath.fdlibm` prefers the compiled accelerator when it builds and passes its self-test;
this module always names the Python functions, so tests can check both implementations and a
process can use them on purpose. Same functions, same results, about ten times slower per call.

Algorithm: Sun fdlibm 5.3 (Copyright (C) 1993 Sun Microsystems, freely usable with its notice kept).
"""

from __future__ import annotations

from tbsim.jmath._inverse import acos, asin, atan, atan2
from tbsim.jmath._log import log
from tbsim.jmath._tan import tan
from tbsim.jmath._trig import cos, sin

__all__ = ["acos", "asin", "atan", "atan2", "cos", "log", "sin", "tan"]
