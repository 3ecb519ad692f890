"""The compiled fdlibm accelerator and the pure-Python port give Java StrictMath's bits, and the
accelerator never changes a result: every row of spec/fdlibm-vectors.txt and of
data/tan-atan-vectors.txt for both implementations, special values (±0, NaN payloads, ±∞,
subnormals, huge arguments) and random bit patterns equal between them.

The compiled half skips when the install has no compiled fdlibm (a pure-Python install, or
``TBSIM_PURE_PYTHON`` / ``TBSIM_NO_COMPILED_MATH`` set). The loader is tested too: the self-test
that rejects a wrong module, the environment switches, and the silent fallback when the extension
is missing.
"""

from __future__ import annotations

import math
import os
import struct
import subprocess
import sys
from collections.abc import Callable
from pathlib import Path
from types import ModuleType, SimpleNamespace

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from tbsim import jmath
from tbsim.jmath import _selftest, fdlibm, fdlibm_py

CHECKOUT = Path(__file__).resolve().parents[2]
SPEC_VECTORS = CHECKOUT.parent / "shared" / "spec" / "fdlibm-vectors.txt"
TAN_ATAN_VECTORS = Path(__file__).resolve().parent / "data" / "tan-atan-vectors.txt"
FUNCTIONS = ("sin", "cos", "tan", "atan", "atan2", "acos", "log")

_U64 = struct.Struct(">Q")
_F64 = struct.Struct(">d")
_DEFAULT_NAN_BITS = _U64.unpack(_F64.pack(math.inf - math.inf))[0]
_NAN_BITS_COMPARABLE = _DEFAULT_NAN_BITS == 0xFFF8000000000000  # the Java vectors' x86-64 NaN

COMPILED = _selftest.load_compiled()
#: why the compiled half cannot run: switched off on purpose (an opt-out the suite's conftest
#: allows), or an install without the extension (a failure under TBSIM_REQUIRE_ALL=1)
NO_COMPILED = (f"opted out: {_selftest.status}" if _selftest.disabled_by_environment()
               else f"no compiled fdlibm in this install: {_selftest.status}")
IMPLEMENTATIONS = {
    "python": fdlibm_py,
    "compiled": pytest.param(COMPILED, marks=pytest.mark.skipif(COMPILED is None, reason=NO_COMPILED)),
}


def _f(bits: int) -> float:
    return _F64.unpack(_U64.pack(bits))[0]


def _bits(x: float) -> int:
    return _U64.unpack(_F64.pack(x))[0]


def _same(got: float, want_bits: int) -> bool:
    if _bits(got) == want_bits:
        return True
    return not _NAN_BITS_COMPARABLE and math.isnan(_f(want_bits)) and math.isnan(got)


def _rows(path: Path) -> list[list[int]]:
    with open(path, encoding="utf-8") as fh:
        return [[int(h, 16) for h in line.split()] for line in fh if line.strip() and not line.startswith("#")]


# (result column, call) for spec/fdlibm-vectors.txt: x y c sin(x) cos(x) atan2(y,x) acos(c) log(|x|)
SPEC_CASES: dict[str, tuple[int, Callable[[ModuleType, float, float, float], float]]] = {
    "sin": (3, lambda m, x, y, c: m.sin(x)),
    "cos": (4, lambda m, x, y, c: m.cos(x)),
    "atan2": (5, lambda m, x, y, c: m.atan2(y, x)),
    "acos": (6, lambda m, x, y, c: m.acos(c)),
    "log": (7, lambda m, x, y, c: m.log(abs(x))),
}


@pytest.mark.skipif(not SPEC_VECTORS.is_file(), reason=f"needs ../shared: {SPEC_VECTORS} not found")
@pytest.mark.parametrize("impl", list(IMPLEMENTATIONS.values()), ids=list(IMPLEMENTATIONS))
@pytest.mark.parametrize("name", list(SPEC_CASES))
def test_every_spec_vector_row_matches_java_bits(impl: ModuleType, name: str) -> None:
    col, call = SPEC_CASES[name]
    rows = _rows(SPEC_VECTORS)
    assert len(rows) == 22960
    misses = []
    for row in rows:
        got = call(impl, _f(row[0]), _f(row[1]), _f(row[2]))
        if not _same(got, row[col]):
            misses.append(f"in=({row[0]:016x},{row[1]:016x},{row[2]:016x}) got {_bits(got):016x} want {row[col]:016x}")
    assert not misses, f"{name}: {len(misses)} rows differ; first: {misses[:3]}"


@pytest.mark.parametrize("impl", list(IMPLEMENTATIONS.values()), ids=list(IMPLEMENTATIONS))
def test_every_tan_atan_vector_row_matches_java_bits(impl: ModuleType) -> None:
    rows = _rows(TAN_ATAN_VECTORS)
    assert len(rows) == 4844
    misses = [(x, "tan") for x, t, a in rows if not _same(impl.tan(_f(x)), t)]
    misses += [(x, "atan") for x, t, a in rows if not _same(impl.atan(_f(x)), a)]
    assert not misses, f"{len(misses)} rows differ; first: {[f'{n}({x:016x})' for x, n in misses[:3]]}"


MIN_SUB = 5e-324
MAX_SUB = 2.225073858507201e-308
MIN_NORMAL = 2.2250738585072014e-308
SPECIAL_ARGUMENTS = [
    0.0, -0.0, math.inf, -math.inf, math.nan, -math.nan, _f(0x7FF8000000000123), _f(0xFFF4000000000001),
    MIN_SUB, -MIN_SUB, MAX_SUB, -MAX_SUB, MIN_NORMAL, 1.0, -1.0, 0.5, -0.5, 2.0, 1e-300, -1e-300,
    math.pi / 4, math.pi / 2, math.pi, 2 * math.pi, 3 * math.pi / 4, 1647099.0, 1647100.0, 2.0**20 * math.pi,
    1e22, -1e22, 1e300, -1e300, 1.7976931348623157e308, -1.7976931348623157e308, 2.0**66, 2.0**-29,
    2.0**60, 2.0**-60, 7.450580596923828e-09,
]


@pytest.mark.skipif(COMPILED is None, reason="no compiled fdlibm here")
@pytest.mark.parametrize("name", [n for n in FUNCTIONS if n != "atan2"])
def test_compiled_equals_python_on_special_values(name: str) -> None:
    c, p = getattr(COMPILED, name), getattr(fdlibm_py, name)
    for x in SPECIAL_ARGUMENTS:
        for a in (x, -x):
            assert _bits(c(a)) == _bits(p(a)), f"{name}({a!r}) [{_bits(a):016x}]"


@pytest.mark.skipif(COMPILED is None, reason="no compiled fdlibm here")
def test_compiled_atan2_equals_python_on_all_pairs_of_special_values() -> None:
    args = SPECIAL_ARGUMENTS + [-x for x in SPECIAL_ARGUMENTS]
    for y in args:
        for x in args:
            assert _bits(COMPILED.atan2(y, x)) == _bits(fdlibm_py.atan2(y, x)), f"atan2({y!r}, {x!r})"


@pytest.mark.skipif(COMPILED is None, reason="no compiled fdlibm here")
def test_compiled_documented_special_results() -> None:
    c = COMPILED
    assert _bits(c.sin(-0.0)) == _bits(-0.0) and _bits(c.tan(-0.0)) == _bits(-0.0)
    assert c.cos(-0.0) == 1.0 and c.sin(MIN_SUB) == MIN_SUB and c.atan(-MIN_SUB) == -MIN_SUB
    assert all(math.isnan(f(v)) for f in (c.sin, c.cos, c.tan) for v in (math.inf, -math.inf, math.nan))
    assert _bits(c.sin(_f(0x7FF8000000000123))) == 0x7FF8000000000123  # NaN payload kept
    assert c.atan2(0.0, -0.0) == math.pi and c.atan2(-0.0, -0.0) == -math.pi
    assert c.atan2(math.inf, -math.inf) == 3 * math.pi / 4 and c.atan(math.inf) == math.pi / 2
    assert c.acos(-1.0) == math.pi and c.acos(1.0) == 0.0 and math.isnan(c.acos(1.5))
    assert c.log(0.0) == -math.inf and c.log(math.inf) == math.inf and math.isnan(c.log(-1.0))
    assert c.log(MIN_SUB) == fdlibm_py.log(MIN_SUB)
    assert c.sin(1) == c.sin(1.0) and c.atan2(1, 2) == c.atan2(1.0, 2.0)  # ints convert like float()
    with pytest.raises(TypeError):
        c.sin("1")
    with pytest.raises(TypeError):
        c.atan2(1.0)


any_double = st.integers(min_value=0, max_value=2**64 - 1).map(_f)
angle = st.floats(min_value=-1e7, max_value=1e7)


@pytest.mark.skipif(COMPILED is None, reason="no compiled fdlibm here")
@pytest.mark.parametrize("name", [n for n in FUNCTIONS if n != "atan2"])
@given(st.one_of(any_double, angle))
@settings(max_examples=1500, deadline=None)
def test_compiled_equals_python_on_random_doubles(name: str, x: float) -> None:
    assert _bits(getattr(COMPILED, name)(x)) == _bits(getattr(fdlibm_py, name)(x))


@pytest.mark.skipif(COMPILED is None, reason="no compiled fdlibm here")
@given(st.one_of(any_double, angle), st.one_of(any_double, angle))
@settings(max_examples=3000, deadline=None)
def test_compiled_atan2_equals_python_on_random_doubles(y: float, x: float) -> None:
    assert _bits(COMPILED.atan2(y, x)) == _bits(fdlibm_py.atan2(y, x))


@pytest.mark.skipif(COMPILED is None, reason="no compiled fdlibm here")
def test_compiled_equals_python_next_to_multiples_of_half_pi() -> None:
    """Where the reduction cancels (fdlibm's second and third rounds), up to 2^19·π/2 and beyond."""
    for n in [*range(1, 200), 1000, 4096, 65535, 333333, 524287, 524288, 700000, 2**30, 2**50]:
        centre = _bits(n * (math.pi / 2))
        for d in range(-3, 4):
            for x in (_f(centre + d), -_f(centre + d)):
                for name in ("sin", "cos", "tan"):
                    assert _bits(getattr(COMPILED, name)(x)) == _bits(getattr(fdlibm_py, name)(x)), (name, x)


def test_self_test_vectors_are_the_python_ports_results() -> None:
    assert len(_selftest.SELF_TEST_VECTORS) >= 40
    assert {name for name, _, _ in _selftest.SELF_TEST_VECTORS} == set(FUNCTIONS)
    assert _selftest.self_test(fdlibm_py) is None


def test_self_test_rejects_a_module_one_ulp_off() -> None:
    wrong = SimpleNamespace(**{n: getattr(fdlibm_py, n) for n in FUNCTIONS})
    wrong.sin = lambda x: math.nextafter(fdlibm_py.sin(x), math.inf) if x != 0.0 else x
    problem = _selftest.self_test(wrong)  # type: ignore[arg-type]
    assert problem is not None and problem.startswith("sin(")
    wrong.sin, wrong.atan2 = fdlibm_py.sin, math.atan2
    assert _selftest.self_test(wrong) is not None  # type: ignore[arg-type]


def test_implementation_reports_what_fdlibm_exports() -> None:
    assert jmath.implementation() == fdlibm.IMPLEMENTATION
    if COMPILED is not None and not _selftest.disabled_by_environment():
        assert jmath.implementation() == "compiled"
        assert type(fdlibm.sin).__name__ == "builtin_function_or_method"
    elif fdlibm.IMPLEMENTATION == "python":
        assert fdlibm.sin is fdlibm_py.sin


def _run(code: str, **env: str) -> subprocess.CompletedProcess[str]:
    full_env = {**os.environ, **env}
    return subprocess.run([sys.executable, "-c", code], cwd=CHECKOUT, env=full_env, capture_output=True,
                          text=True, timeout=120, check=False)


@pytest.mark.parametrize("variable", ["TBSIM_PURE_PYTHON", "TBSIM_NO_COMPILED_MATH"])
def test_environment_variable_forces_python_in_a_fresh_process(variable: str) -> None:
    out = _run("from tbsim import jmath; from tbsim.jmath import _selftest; print(jmath.implementation()); "
               "print(_selftest.status)", **{variable: "1"})
    assert out.returncode == 0, out.stderr
    assert out.stdout.splitlines() == ["python", f"python: {variable} is set"]


def test_missing_extension_falls_back_silently() -> None:
    blocker = ("import sys\n"
               "class Block:\n"
               "    def find_spec(self, name, path=None, target=None):\n"
               "        if name == 'tbsim.jmath._cfdlibm': raise ImportError(name)\n"
               "sys.meta_path.insert(0, Block())\n"
               "import tbsim; from tbsim import jmath; jmath.use('exact')\n"
               "print(jmath.implementation(), repr(jmath.sin(1.0))); print(tbsim.build())\n")
    out = _run(blocker, TBSIM_PURE_PYTHON="", TBSIM_NO_COMPILED_MATH="")
    assert out.returncode == 0 and out.stderr == "", out.stderr
    first, second = out.stdout.splitlines()
    assert first.split() == ["python", repr(fdlibm_py.sin(1.0))]
    assert second != "compiled build" and "no compiled fdlibm in this install" in second


@pytest.mark.skipif(COMPILED is None, reason=NO_COMPILED)
def test_a_module_failing_its_self_test_is_not_used(monkeypatch: pytest.MonkeyPatch) -> None:
    broken = list(_selftest.SELF_TEST_VECTORS)
    name, args, want = broken[5]
    broken[5] = (name, args, (want or 0) ^ 1)  # a wrong expectation stands for a miscompiled module
    monkeypatch.setattr(_selftest, "SELF_TEST_VECTORS", tuple(broken))
    assert _selftest.load_compiled() is None and "self-test" in _selftest.status


def test_nothing_is_compiled_at_run_time() -> None:
    """The extension comes from the install (setup.py); the loader only imports it."""
    source = Path(_selftest.__file__).read_text(encoding="utf-8")
    assert "subprocess" not in source and "sysconfig" not in source
