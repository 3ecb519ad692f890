"""Every row of spec/fdlibm-vectors.txt (Java StrictMath outputs as IEEE-754 bits) matches bit for bit.

The vectors are read from the shared spec folder beside the checkout (``../shared/spec``), which
CI lays out too; the tests skip when it is absent. NaN rows carry the x86-64 default NaN (sign bit set) where fdlibm computes 0/0 or
∞-∞; on a machine whose hardware default NaN differs, NaN results are compared as NaN only.
"""

from __future__ import annotations

import math
import struct
from pathlib import Path

import pytest

from tbsim.jmath import fdlibm

VECTORS = Path(__file__).resolve().parents[2].parent / "shared" / "spec" / "fdlibm-vectors.txt"
if not VECTORS.is_file():
    pytest.skip(f"{VECTORS} not found (the shared spec folder is not beside the checkout)",
                allow_module_level=True)
_U64 = struct.Struct(">Q")
_F64 = struct.Struct(">d")
_HW_DEFAULT_NAN_BITS = _U64.unpack(_F64.pack(float("inf") - float("inf")))[0]
_NAN_BITS_COMPARABLE = _HW_DEFAULT_NAN_BITS == 0xFFF8000000000000


def _f(bits: int) -> float:
    return _F64.unpack(_U64.pack(bits))[0]


def _bits(x: float) -> int:
    return _U64.unpack(_F64.pack(x))[0]


def _load() -> list[list[int]]:
    rows = []
    with open(VECTORS, encoding="ascii") as fh:
        for line in fh:
            if line.startswith("#") or not line.strip():
                continue
            rows.append([int(h, 16) for h in line.split()])
    return rows


ROWS = _load()

# column of the expected result, and how the function is applied to (x, y, c)
CASES = {
    "sin": (3, lambda x, y, c: fdlibm.sin(x)),
    "cos": (4, lambda x, y, c: fdlibm.cos(x)),
    "atan2": (5, lambda x, y, c: fdlibm.atan2(y, x)),
    "acos": (6, lambda x, y, c: fdlibm.acos(c)),
    "log": (7, lambda x, y, c: fdlibm.log(abs(x))),
}


def test_vector_file_is_complete() -> None:
    assert len(ROWS) == 22960
    assert all(len(r) == 8 for r in ROWS)


def _same(got: float, want_bits: int) -> bool:
    got_bits = _bits(got)
    if got_bits == want_bits:
        return True
    want = _f(want_bits)
    return not _NAN_BITS_COMPARABLE and math.isnan(want) and math.isnan(got)


@pytest.mark.parametrize("name", list(CASES))
def test_every_vector_row_matches_java_bits(name: str) -> None:
    col, call = CASES[name]
    mismatches = []
    for row in ROWS:
        x, y, c = _f(row[0]), _f(row[1]), _f(row[2])
        got = call(x, y, c)
        if not _same(got, row[col]):
            mismatches.append((row[0], row[1], row[2], _bits(got), row[col]))
    detail = ", ".join(
        f"in=({a:016x},{b:016x},{c:016x}) got {g:016x} want {w:016x}" for a, b, c, g, w in mismatches[:5]
    )
    assert not mismatches, f"{name}: {len(mismatches)} of {len(ROWS)} rows differ; first: {detail}"
