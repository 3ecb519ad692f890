"""Build-on-first-use of the compiled fdlibm accelerator (``_cfdlibm.c``), with silent fallback.

The package ships no binary extension (its build is declarative), yet the exact math mode spends
most of a game in fdlibm. So the first process that needs it compiles ``_cfdlibm.c`` with the C
compiler Python was built with, into a private per-user cache (``$XDG_CACHE_HOME/tbsim`` or
``~/.cache/tbsim``, mode 0700), under a name keyed by the sources, the compiler command and the
Python ABI; later processes just load it. The file is compiled to a temporary name and moved into
place with :func:`os.replace`, so concurrent first runs are safe.

The module is used only if it reproduces a table of known Java StrictMath results bit for bit
(:data:`SELF_TEST_VECTORS`); otherwise, or if anything else goes wrong (no compiler, no Python
headers, compile error, unwritable home), :func:`load_compiled` returns ``None`` and the caller
keeps the pure-Python port. ``TBSIM_NO_COMPILED_MATH=1`` forces that. :data:`status` says why.
"""

from __future__ import annotations

import hashlib
import importlib.machinery
import importlib.util
import math
import os
import shlex
import shutil
import stat
import struct
import subprocess
import sys
import sysconfig
import tempfile
from pathlib import Path
from types import ModuleType

MODULE_NAME = "tbsim.jmath._cfdlibm"
#: The translation unit handed to the compiler, then the files it includes (all in the hash).
SOURCES = ("_cfdlibm.c", "_cfdlibm_trig.c", "_cfdlibm_inverse.c")
#: IEEE double semantics: each operation rounded on its own (no FMA contraction, no x87 excess
#: precision, no fast-math reassociation). The C source refuses to compile without them.
CFLAGS = ("-O2", "-fno-fast-math", "-ffp-contract=off", "-fexcess-precision=standard")
#: Libraries after the source: libm for ldexp/sqrt (the interpreter usually has it loaded anyway).
LIBS = ("-lm",)
DISABLE_ENV = "TBSIM_NO_COMPILED_MATH"
COMPILE_TIMEOUT_S = 120.0
#: Bump to invalidate every cached build (part of the key).
BUILD_SCHEME = 1

#: Why the last :func:`load_compiled` call gave what it gave (for diagnostics; never printed).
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


def disabled_by_environment() -> bool:
    """True when ``TBSIM_NO_COMPILED_MATH`` asks for the pure-Python port (any value but empty or 0)."""
    return os.environ.get(DISABLE_ENV, "").strip() not in ("", "0")


def cache_directory() -> Path:
    """The private build cache, created mode 0700; refuses one that is not a directory we own."""
    base = os.environ.get("XDG_CACHE_HOME", "")
    root = Path(base) if base and os.path.isabs(base) else Path.home() / ".cache"
    directory = root / "tbsim"
    directory.mkdir(mode=0o700, parents=True, exist_ok=True)
    info = os.lstat(directory)
    if not stat.S_ISDIR(info.st_mode):
        raise OSError(f"{directory} is not a directory")
    if hasattr(os, "getuid"):
        if info.st_uid != os.getuid():
            raise OSError(f"{directory} belongs to another user")
        if info.st_mode & 0o077:
            os.chmod(directory, 0o700)
    return directory


def compiler_command() -> list[str]:
    """The compile-and-link command, without source and output: Python's CC, our flags, its LDSHARED flags."""
    cc = shlex.split(sysconfig.get_config_var("CC") or "")
    if not cc or shutil.which(cc[0]) is None:
        raise OSError("no C compiler (sysconfig CC) on PATH")
    include = sysconfig.get_paths()["include"]
    if not os.path.isfile(os.path.join(include, "Python.h")):
        raise OSError(f"no Python.h in {include}")
    ccshared = shlex.split(sysconfig.get_config_var("CCSHARED") or "-fPIC")
    ldshared = shlex.split(sysconfig.get_config_var("LDSHARED") or "")
    link = ldshared[len(cc):] if ldshared[: len(cc)] == cc else ["-shared"]
    return [*cc, *CFLAGS, *ccshared, "-I", include, *link]


def _read_sources() -> list[bytes]:
    here = Path(__file__).resolve().parent
    return [(here / name).read_bytes() for name in SOURCES]


def build_key(sources: list[bytes], command: list[str]) -> str:
    """A hash of everything the built module depends on: sources, command, Python version and ABI."""
    h = hashlib.sha256()
    parts = [
        f"scheme {BUILD_SCHEME}",
        sys.version,
        sys.implementation.cache_tag or "",
        sysconfig.get_config_var("EXT_SUFFIX") or "",
        sysconfig.get_platform(),
        "\0".join(command),
        "\0".join(LIBS),
    ]
    for p in parts:
        h.update(p.encode("utf-8", "surrogateescape") + b"\n")
    for s in sources:
        h.update(len(s).to_bytes(8, "little") + s)
    return h.hexdigest()[:24]


def _compile(command: list[str], directory: Path, target: Path) -> None:
    """Compile into a temporary file beside ``target``, then move it into place atomically.

    Never write the target in place: a process that has it loaded maps that very file, and
    :func:`os.replace` gives the new build a new inode while the old one lives on for its users.
    """
    source = Path(__file__).resolve().parent / SOURCES[0]
    fd, tmp_name = tempfile.mkstemp(prefix=".build-", suffix=target.suffix, dir=directory)
    os.close(fd)
    tmp = Path(tmp_name)
    try:
        result = subprocess.run(
            [*command, str(source), "-o", str(tmp), *LIBS],
            stdin=subprocess.DEVNULL, capture_output=True,
            timeout=COMPILE_TIMEOUT_S, check=False,
        )
        if result.returncode != 0:
            tail = result.stderr.decode("utf-8", "replace").strip().splitlines()[-3:]
            raise OSError(f"compiler exit {result.returncode}: {' | '.join(tail)}")
        os.chmod(tmp, 0o700)
        os.replace(tmp, target)
    finally:
        if tmp.exists():
            tmp.unlink()


def _load(path: Path) -> ModuleType:
    loader = importlib.machinery.ExtensionFileLoader(MODULE_NAME, str(path))
    spec = importlib.util.spec_from_file_location(MODULE_NAME, str(path), loader=loader)
    if spec is None:
        raise ImportError(f"cannot load {path}")
    module = importlib.util.module_from_spec(spec)
    loader.exec_module(module)
    return module


def _is_ours(path: Path) -> bool:
    info = os.lstat(path)
    if not stat.S_ISREG(info.st_mode):
        return False
    return not hasattr(os, "getuid") or (info.st_uid == os.getuid() and not info.st_mode & 0o022)


def load_compiled() -> ModuleType | None:
    """The self-tested compiled fdlibm module (built now if not cached), or ``None`` to use pure Python."""
    global status
    if disabled_by_environment():
        status = f"python: {DISABLE_ENV} is set"
        return None
    try:
        command = compiler_command()
        key = build_key(_read_sources(), command)
        directory = cache_directory()
        suffix = sysconfig.get_config_var("EXT_SUFFIX") or ".so"
        target = directory / f"_cfdlibm-{key}{suffix}"
        rejected = directory / f"_cfdlibm-{key}.rejected"
        if rejected.exists():  # this build failed its self-test before: do not rebuild every run
            status = f"python: {target.name} failed its self-test earlier ({rejected})"
            return None
        built = False
        if not (target.exists() and _is_ours(target)):
            _compile(command, directory, target)
            built = True
        try:
            module = _load(target)
        except ImportError:
            if built:
                raise
            _compile(command, directory, target)  # a damaged cached file: build it again, once
            built = True
            module = _load(target)
        problem = self_test(module)
        if problem is not None:
            rejected.write_text(problem + "\n", encoding="utf-8")
            status = f"python: compiled module failed its self-test: {problem}"
            return None
    except Exception as exc:  # noqa: BLE001 - any failure at all means: keep the pure-Python port
        status = f"python: {type(exc).__name__}: {exc}"
        return None
    sys.modules.setdefault(MODULE_NAME, module)
    status = f"compiled: {'built' if built else 'cached'} {target}"
    return module
