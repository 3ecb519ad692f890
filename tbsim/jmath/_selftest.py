"""Loading the compiled fdlibm (``_cfdlibm``, built by ``pip install``) only after it proves exact.

The extension is built at install time from ``_cfdlibm.c`` with IEEE flags (setup.py). It is used
only if it reproduces a table of known Java StrictMath results bit for bit
(:data:`SELF_TEST_VECTORS`), which guards against a compiler that ignored the flags; otherwise, or
if it is absent (a pure-Python install) or ``TBSIM_PURE_PYTHON`` / ``TBSIM_NO_COMPILED_MATH`` is
set, :func:`load_compiled` returns ``None`` and the caller keeps the pure-Python port, which gives
the same bits. :data:`status` says why. Nothing is compiled at run time.
"""

from __future__ import annotations

import importlib
import math
import os
import struct
from types import ModuleType

MODULE_NAME = "tbsim.jmath._cfdlibm"
#: Forces the pure-Python fdlibm alone (``TBSIM_PURE_PYTHON`` forces every pure-Python twin).
DISABLE_ENV = "TBSIM_NO_COMPILED_MATH"
PURE_ENV = "TBSIM_PURE_PYTHON"

#: Why the last :func:`load_compiled` call gave what it gave (for diagnostics).
status = "not tried"

# (function, argument bits, expected result bits); ``None`` means the platform's default NaN
# (``inf - inf``). Java StrictMath results from spec/fdlibm-vectors.txt and
# tests/jmath/data/tan-atan-vectors.txt, chosen to pass through every branch (the argument
# reduction bands, cancellation next to n·π/2, huge arguments, each atan interval, the quadrants of
# atan2, subnormals), plus the special values that Java's StrictMath documents.
SELF_TEST_VECTORS: tuple[tuple[str, tuple[int, ...], int | None], ...] = (
    ("sin", (0x0000000000000000,), 0x0000000000000000),
    ("cos", (0xBD8A636641C4DF1A,), 0x3FF0000000000000),
    ("sin", (0x3FD006F240856970,), 0x3FCFB864960FE73C),
    ("cos", (0xBFC15173F818D6C0,), 0x3FEFB5226F00CFC1),
    ("sin", (0x3FD398A59DC0ED60,), 0x3FD34AA026F6FEFC),
    ("cos", (0xBFDCA77B9352B7A0,), 0x3FECD88F340A4433),
    ("sin", (0x3FF1840C105ABB60,), 0x3FEC711DFAFD2CFE),
    ("cos", (0xC0014E45861FAA5C,), 0xBFE1DE2F2E985892),
    ("sin", (0x3FF921FB5443F851,), 0x3FF0000000000000),
    ("cos", (0xBFF921FB544461DF,), 0xBD8A635CB3B399D7),
    ("sin", (0x400B39CCEF790C84,), 0xBFD08DD08AE51EFC),
    ("cos", (0xC015645EC6F106E4,), 0x3FE2FF74D48D0824),
    ("sin", (0x401F6A7A29552B2C,), 0x3FF0000000000000),
    ("cos", (0xC02921FB544433B1,), 0x3FF0000000000000),
    ("sin", (0x412E848000000000,), 0xBFD6664B2568D867),
    ("cos", (0xC0FB59CE05010F39,), 0x3FEE65C5FDBFD3FD),
    ("sin", (0x41CDCD6500000000,), 0x3FE1778CAE83C69B),
    ("cos", (0xFAA4968011F79692,), 0xBFD4A061FF6065CB),
    ("sin", (0x7E37E43C8800759C,), 0xBFEA2C16B010E385),
    ("cos", (0xFE37E43C8800759C,), 0xBFE2699022ADC4C1),
    ("sin", (0xC02921FB544433B1,), 0xBD8A62E59D9CCEBA),
    ("sin", (0xC02921FB5444317E,), 0xBD8196E59D9CCEBA),
    ("cos", (0xC022D97C7F33286B,), 0xBFF0000000000000),
    ("sin", (0x8000000000000000,), 0x8000000000000000),
    ("sin", (0x7FF0000000000000,), None),
    ("cos", (0x7FF8000000000123,), 0x7FF8000000000123),
    ("atan2", (0x3FF7CAB8FA57D114, 0x3FF1840C105ABB60), 0x3FEDF52F51A71C5B),
    ("atan2", (0xBFE63627CADF684C, 0x400FAD8F0AC8C350), 0xBFC63630A1DDA01C),
    ("atan2", (0x3FEE8F4A3DC24AD4, 0xC015645EC6F106E4), 0x4007B8161C2F3F6F),
    ("atan2", (0xBFAF7F0E9B5D62C0, 0xC015925B66B4F090), 0xC0090A9F1EC1434C),
    ("atan2", (0xBFEEA5295797E140, 0x3FD398A59DC0ED60), 0xBFF42E724E6DDEA2),
    ("atan2", (0xBFFA92A3032FB7D0, 0xBFD97205B94283A0), 0xBFFCE46C869F5F82),
    ("atan2", (0x3FFE2131AE938664, 0xBFEC1784DDB0EAC0), 0x40000E63BFC5B885),
    ("atan2", (0x3FFE414505C5C8EA, 0x3FB646F4E9067500), 0x3FF8659E395A058E),
    ("atan2", (0x81A56E1FC2F8F359, 0x3FF0000000000000), 0x81A56E1FC2F8F359),
    ("atan2", (0xC00921FB54442D18, 0x3FF0000000000000), 0xBFF433B8A322DDD2),
    ("atan2", (0x0000000000000000, 0x8000000000000000), 0x400921FB54442D18),
    ("atan2", (0x8000000000000000, 0x8000000000000000), 0xC00921FB54442D18),
    ("atan2", (0x7FF0000000000000, 0xFFF0000000000000), 0x4002D97C7F3321D2),
    ("atan2", (0xFFF0000000000000, 0x7FF0000000000000), 0xBFE921FB54442D18),
    ("atan2", (0x3FF0000000000000, 0x0000000000000000), 0x3FF921FB54442D18),
    ("atan2", (0x7E37E43C8800759C, 0x01A56E1FC2F8F359), 0x3FF921FB54442D18),
    ("atan2", (0x01A56E1FC2F8F359, 0xFE37E43C8800759C), 0x400921FB54442D18),
    ("acos", (0xBFED27173879FE42,), 0x4005BB7F6AE7689C),
    ("acos", (0xBFD2940B6A52BA0C,), 0x3FFDD85BD201BE46),
    ("acos", (0x3FB2DC1542075380,), 0x3FF7F3F3F3D87030),
    ("acos", (0x3FEBA22642A082D6,), 0x3FE0E9CF31170888),
    ("acos", (0xBFF0000000000000,), 0x400921FB54442D18),
    ("acos", (0x4000000000000000,), None),
    ("log", (0x0000000000000001,), 0xC0874385446D71C3),
    ("log", (0x3FD398A59DC0ED60,), 0xBFF2EFCB49736C33),
    ("log", (0x3FF0000000000000,), 0x0000000000000000),
    ("log", (0x3FF671BD1C216958,), 0x3FD5A9201DBD5C25),
    ("log", (0x430C6BF526340000,), 0x404144F69FF9FFC4),
    ("log", (0x8000000000000000,), 0xFFF0000000000000),
    ("log", (0xBFF0000000000000,), None),
    ("tan", (0x0000000000000001,), 0x0000000000000001),
    ("tan", (0x3FA7B771FDF1F000,), 0x3FA7BBCA9D6C9F02),
    ("tan", (0xBFE5C7AC64ECF920,), 0xBFE9E903F81683E6),
    ("tan", (0xC00182E02106C274,), 0x3FF68071F59151B2),
    ("tan", (0x400D7585C45AFCE8,), 0x3FE337581F378961),
    ("tan", (0x4158EFE80F729802,), 0xBDE6B53831306C8D),
    ("tan", (0x8000000000000000,), 0x8000000000000000),
    ("atan", (0x0000000000000001,), 0x0000000000000001),
    ("atan", (0xBFD57D11235DF340,), 0xBFD4BB4B97725413),
    ("atan", (0xBFE3FF8685ECAC50,), 0xBFE1DFB450A0BB85),
    ("atan", (0xBFF0864CD7D91960,), 0xBFE9A61AB05C9C28),
    ("atan", (0xC00182E02106C274,), 0xBFF246B355883880),
    ("atan", (0x400D7585C45AFCE8,), 0x3FF4E3DA44DA3A48),
    ("atan", (0x7506AC5B262CA1FF,), 0x3FF921FB54442D18),
)

_U64 = struct.Struct("<Q")
_F64 = struct.Struct("<d")


def _float(bits: int) -> float:
    return _F64.unpack(_U64.pack(bits))[0]


def _bits(x: float) -> int:
    return _U64.unpack(_F64.pack(x))[0]


def self_test(module: ModuleType) -> str | None:
    """``None`` if ``module`` reproduces every :data:`SELF_TEST_VECTORS` row bit for bit, else the first miss."""
    default_nan = _bits(math.inf - math.inf)
    for name, args, want in SELF_TEST_VECTORS:
        got = _bits(getattr(module, name)(*(_float(a) for a in args)))
        expected = default_nan if want is None else want
        if got != expected:
            shown = ", ".join(f"{a:016x}" for a in args)
            return f"{name}({shown}) gave {got:016x}, Java gives {expected:016x}"
    return None


def _flag(name: str) -> bool:
    return os.environ.get(name, "").strip() not in ("", "0")


def disabled_by_environment() -> bool:
    """True when ``TBSIM_PURE_PYTHON`` or ``TBSIM_NO_COMPILED_MATH`` asks for pure Python (any value but empty or 0)."""
    return _flag(PURE_ENV) or _flag(DISABLE_ENV)


def load_compiled() -> ModuleType | None:
    """The self-tested compiled fdlibm module, or ``None`` to use the pure-Python port."""
    global status
    if disabled_by_environment():
        status = f"python: {PURE_ENV if _flag(PURE_ENV) else DISABLE_ENV} is set"
        return None
    try:
        module = importlib.import_module(MODULE_NAME)
    except ImportError:
        status = "python: no compiled fdlibm in this install"
        return None
    problem = self_test(module)
    if problem is not None:
        status = f"python: compiled module failed its self-test: {problem}"
        return None
    status = f"compiled: {module.__file__}"
    return module
