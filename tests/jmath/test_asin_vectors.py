"""fdlibm ``asin`` matches Java's StrictMath.asin (and Math.asin, which delegates to it) bit for bit on
every row of data/asin-vectors.txt (x, StrictMath.asin(x), Math.asin(x) as IEEE-754 bits, produced on
OpenJDK 17 with the reference runs' flags; its header says how). MattiHetero is the stock team that
needs it."""

from __future__ import annotations

import math
import struct
from pathlib import Path

from tbsim import jmath
from tbsim.jmath import fdlibm, fdlibm_py

VECTORS = Path(__file__).resolve().parent / "data" / "asin-vectors.txt"
_U64 = struct.Struct(">Q")
_F64 = struct.Struct(">d")
_NAN_BITS_COMPARABLE = _U64.unpack(_F64.pack(math.inf - math.inf))[0] == 0xFFF8000000000000


def _f(bits: int) -> float:
    return _F64.unpack(_U64.pack(bits))[0]


def _bits(x: float) -> int:
    return _U64.unpack(_F64.pack(x))[0]


def _rows() -> list[tuple[int, int, int]]:
    rows = []
    for line in VECTORS.read_text(encoding="utf-8").splitlines():
        if line.startswith("#") or not line.strip():
            continue
        x, strict, plain = (int(h, 16) for h in line.split())
        rows.append((x, strict, plain))
    return rows


def test_asin_matches_java_bit_for_bit() -> None:
    rows = _rows()
    assert len(rows) > 4000
    bad = []
    for x, strict, plain in rows:
        assert strict == plain  # Math.asin is StrictMath.asin under the reference flags
        got = fdlibm_py.asin(_f(x))
        if got != got and not _NAN_BITS_COMPARABLE:
            ok = _f(strict) != _f(strict)
        else:
            ok = _bits(got) == strict
        if not ok:
            bad.append((hex(x), hex(strict), hex(_bits(got))))
    assert bad == []


def test_exact_mode_binds_fdlibm_asin() -> None:
    before = jmath.mode()
    try:
        jmath.use("exact")
        assert jmath.asin is fdlibm.asin
        jmath.use("fast")
        assert jmath.asin is math.asin
    finally:
        jmath.use(before)
