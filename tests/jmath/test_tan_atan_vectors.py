"""fdlibm ``tan`` and ``atan`` match Java's StrictMath bit for bit on every row of
data/tan-atan-vectors.txt (x, StrictMath.tan(x), StrictMath.atan(x) as IEEE-754 bits, produced on
OpenJDK 17; its header says how), and :func:`tbsim.jmath.use` binds them in both modes.

NaN inputs come back as the same NaN (fdlibm returns ``x - x`` or ``x + x``, which keep the payload);
tan(±∞) is the x86-64 default NaN (sign bit set). On hardware whose default NaN differs, NaN results
are compared as NaN only.
"""

from __future__ import annotations

import math
import struct
from pathlib import Path

import pytest

from tbsim import jmath
from tbsim.jmath import fdlibm

VECTORS = Path(__file__).resolve().parent / "data" / "tan-atan-vectors.txt"
_U64 = struct.Struct(">Q")
_F64 = struct.Struct(">d")
_NAN_BITS_COMPARABLE = _U64.unpack(_F64.pack(math.inf - math.inf))[0] == 0xFFF8000000000000


def _f(bits: int) -> float:
    return _F64.unpack(_U64.pack(bits))[0]


def _bits(x: float) -> int:
    return _U64.unpack(_F64.pack(x))[0]


def _load() -> list[tuple[int, int, int]]:
    rows = []
    with open(VECTORS, encoding="utf-8") as fh:
        for line in fh:
            if line.startswith("#") or not line.strip():
                continue
            x, t, a = (int(h, 16) for h in line.split())
            rows.append((x, t, a))
    return rows


ROWS = _load()


def test_vector_file_is_complete_and_covers_the_special_arguments() -> None:
    assert len(ROWS) == 4844
    inputs = {x for x, _, _ in ROWS}
    assert len(inputs) == len(ROWS)
    for special in (0.0, -0.0, math.inf, -math.inf, 5e-324, -5e-324, 1.7976931348623157e308, math.pi / 4):
        assert _bits(special) in inputs
    assert any(math.isnan(_f(x)) for x in inputs)
    assert sum(1 for x in inputs if 0 < x & 0x7FFFFFFFFFFFFFFF < 0x0010000000000000) >= 150  # subnormals
    assert sum(1 for x in inputs if 1e100 < abs(_f(x)) < math.inf) >= 300


def _same(got: float, want_bits: int) -> bool:
    if _bits(got) == want_bits:
        return True
    return not _NAN_BITS_COMPARABLE and math.isnan(_f(want_bits)) and math.isnan(got)


@pytest.mark.parametrize("name, col", [("tan", 1), ("atan", 2)])
def test_every_vector_row_matches_java_bits(name: str, col: int) -> None:
    func = getattr(fdlibm, name)
    mismatches = []
    for row in ROWS:
        got = func(_f(row[0]))
        if not _same(got, row[col]):
            mismatches.append((row[0], _bits(got), row[col]))
    detail = ", ".join(f"x={x:016x} got {g:016x} want {w:016x}" for x, g, w in mismatches[:5])
    assert not mismatches, f"{name}: {len(mismatches)} of {len(ROWS)} rows differ; first: {detail}"


def test_known_values_from_the_vectors() -> None:
    # tan(π/4) is one ulp below 1 in fdlibm; atan(1) = π/4; tan(π/2) = 1.633123935319537e16
    assert _bits(fdlibm.tan(math.pi / 4)) == 0x3FEFFFFFFFFFFFFF
    assert fdlibm.atan(1.0) == math.pi / 4
    assert fdlibm.tan(math.pi / 2) == 1.633123935319537e16
    assert _bits(fdlibm.tan(-0.0)) == 0x8000000000000000
    assert math.isnan(fdlibm.tan(math.inf)) and math.isnan(fdlibm.tan(-math.inf))
    assert fdlibm.atan(math.inf) == math.pi / 2 and fdlibm.atan(-math.inf) == -math.pi / 2


def test_both_modes_bind_tan_and_atan() -> None:
    before = jmath.mode()
    try:
        jmath.use("exact")
        assert (jmath.tan, jmath.atan) == (fdlibm.tan, fdlibm.atan)
        jmath.use("fast")
        assert (jmath.tan, jmath.atan) == (math.tan, math.atan)
    finally:
        jmath.use(before)


def test_fdlibm_exports_tan_and_atan() -> None:
    assert {"tan", "atan"} <= set(fdlibm.__all__)
    assert type(fdlibm.tan(0.5)) is float and type(fdlibm.atan(0.5)) is float
