"""Hypothesis strategies for .dsc text, and the check that tbsim survives it.

Two generators: ``scenes()`` writes grammar-aware files (every directive of TeamBots 2.0e with
arguments that are sometimes right and often odd: huge, negative, corrupted or infinite numbers,
words in number slots, quoted text, colours, macros, dictionaries, comments, placeholders, stray
bytes), and ``mutants(seeds)`` applies byte-level mutations (flip, insert, delete, duplicate,
splice, truncate) to real files. ``survive(path)`` runs the command-line ``main`` in this process
on one file and classifies the outcome; anything but a clean exit status is a crash.

Used by tests/fuzz/test_fuzz_dsc.py (a fixed budget in CI) and bench/fuzz_dsc.py (longer runs).
"""

from __future__ import annotations

import contextlib
import io
import signal
from collections.abc import Iterator, Sequence
from pathlib import Path

from hypothesis import strategies as st

ROOT = Path(__file__).resolve().parents[2]

#: The directives and how many arguments each takes (spec §2: bounds 4, object 8, robot 8, ...).
DIRECTIVES = {
    "bounds": 4, "seed": 1, "time": 1, "timeout": 1, "timestep": 1, "maxtimestep": 1,
    "trials": 1, "background": 1, "windowsize": 2, "view_robot_ids": 1, "view_object_info": 1,
    "view_robot_trails": 1, "view_robot_state": 1, "view_icons": 1, "graphics": 1,
    "vision_noise": 3, "object": 8, "linearobject": 10, "robot": 8, "define": 2, "dictionary": 2,
}
CLASSES = [
    "EDU.gatech.cc.is.simulation.SocFieldSmallSim", "EDU.gatech.cc.is.simulation.GolfBallNoiseSim",
    "EDU.gatech.cc.is.simulation.GolfBallSim", "EDU.gatech.cc.is.simulation.ObstacleSim",
    "EDU.gatech.cc.is.abstractrobot.SocSmallSim", "SocSmallSim", "SchemaDemo", "BasicTeam",
    "AIKHomoG", "ControlSystemSS", "Kechze", "NoSuchClass", "os.system", "..", "a.b.c",
]
WEIRD_NUMBERS = [
    "0", "-0", "1", "-1", ".5", "-.5", "1.", "50", "600000", "1e3", "1E-3", "1e400", "-1e400",
    "9" * 400, "." + "9" * 40, "00012", "1.2.3", "--1", "-", ".", "3e", "0x10", "2147483648",
    "9223372036854775808", "-9223372036854775809", "18446744073709551617", "1e17", "NaN",
    "Infinity",
]
PUNCT = list("!#$%&()*+,:;<=>?@`{|}~-/\\\"'")

number = st.one_of(
    st.sampled_from(WEIRD_NUMBERS),
    st.integers(-10**6, 10**6).map(str),
    st.floats(allow_nan=False, allow_infinity=False, width=32).map(lambda x: repr(float(x))),
)
word = st.one_of(st.sampled_from(CLASSES), st.from_regex(r"[A-Za-z_][A-Za-z0-9_.]{0,12}", fullmatch=True))
colour = st.one_of(st.from_regex(r"[xX][0-9A-Fa-fxX]{0,9}", fullmatch=True), number)
quoted = st.text(alphabet=st.characters(min_codepoint=32, max_codepoint=255), max_size=12).map(
    lambda s: '"' + s.replace('"', "") + '"')
odd = st.one_of(st.sampled_from(PUNCT), st.sampled_from(["$x$", "/*", "*/", "//", "\t", "\r", "\xa0",
                                                         "\x89", "\xef\xbb\xbf", "'q'"]))
argument = st.one_of(number, number, word, colour, quoted, odd)


@st.composite
def statement(draw: st.DrawFn) -> str:
    name = draw(st.sampled_from(sorted(DIRECTIVES)))
    n = DIRECTIVES[name]
    if draw(st.integers(0, 9)) == 0:
        name = name.upper() if draw(st.booleans()) else name.capitalize()
    count = draw(st.sampled_from([n, n, n, n - 1, n + 1, 0])) if n else 0
    args = []
    for i in range(max(count, 0)):
        if name.lower() in ("object", "linearobject", "robot") and i == 0:
            args.append(draw(st.sampled_from(CLASSES)))
        elif name.lower() == "robot" and i == 1:
            args.append(draw(st.sampled_from(CLASSES)))
        else:
            args.append(draw(argument))
    sep = draw(st.sampled_from([" ", " ", "  ", "\t", " \\\n"]))
    line = sep.join([name, *args])
    if draw(st.integers(0, 5)) == 0:
        line += " // " + draw(st.text(max_size=10))
    return line


@st.composite
def scenes(draw: st.DrawFn) -> bytes:
    """A whole .dsc file, as bytes (Latin-1, with now and then a raw UTF-8 sequence)."""
    lines = draw(st.lists(st.one_of(statement(), statement(), statement(), argument), max_size=25))
    if draw(st.booleans()):  # a playable core now and then, so later stages are reached
        lines = ["timeout 200", "timestep 50",
                 "object EDU.gatech.cc.is.simulation.SocFieldSmallSim 0 0 0 0 x009000 x000000 0",
                 "object EDU.gatech.cc.is.simulation.GolfBallNoiseSim 0 0 0 0.02 xF0B000 x000000 3",
                 "robot EDU.gatech.cc.is.abstractrobot.SocSmallSim SchemaDemo -0.5 0 0 xEAEA00 xFFFFFF 1",
                 *lines]
    end = draw(st.sampled_from(["\n", "\r\n", "", "\r"]))
    text = end.join(lines) + draw(st.sampled_from(["\n", "", "\r\n"]))
    return text.encode("latin-1", errors="replace")


def seed_files(extra: Sequence[str | Path] = ()) -> list[Path]:
    """The .dsc files in the checkout (descriptions/ and the tests' data), plus ``extra`` dirs."""
    found = sorted(ROOT.glob("descriptions/*.dsc")) + sorted(ROOT.glob("tests/**/data/**/*.dsc"))
    for d in extra:
        found += sorted(Path(d).rglob("*.dsc"))
    return [p for p in found if p.is_file() and p.stat().st_size < 200_000]


@st.composite
def mutants(draw: st.DrawFn, seeds: Sequence[bytes]) -> bytes:
    """A real file with a few byte-level mutations."""
    data = bytearray(draw(st.sampled_from(seeds)))
    for _ in range(draw(st.integers(1, 6))):
        op = draw(st.sampled_from(["flip", "insert", "delete", "dup", "splice", "truncate", "token"]))
        n = len(data)
        at = draw(st.integers(0, max(n - 1, 0)))
        if op == "flip" and n:
            data[at] ^= 1 << draw(st.integers(0, 7))
        elif op == "insert":
            data[at:at] = draw(st.binary(min_size=1, max_size=8))
        elif op == "delete" and n:
            del data[at:at + draw(st.integers(1, 64))]
        elif op == "dup" and n:
            data[at:at] = data[at:at + draw(st.integers(1, 200))]
        elif op == "splice":
            other = draw(st.sampled_from(seeds))
            cut = draw(st.integers(0, len(other)))
            data[at:] = other[cut:]
        elif op == "truncate":
            del data[at:]
        elif op == "token":
            data[at:at] = (" " + draw(argument) + " ").encode("latin-1", errors="replace")
    return bytes(data)


#: Outcome classes: the exit statuses the README documents, and what counts as a crash.
CLEAN = {0: "ok", 1: "control-system error", 2: "input error"}

#: A generous bound on one small file (seconds): a hang, not a speed, is what it catches.
HANG_S = 30.0


class Hang(BaseException):
    pass


@contextlib.contextmanager
def _bounded(seconds: float) -> Iterator[None]:
    def alarm(signum: int, frame: object) -> None:
        raise Hang()

    previous = signal.signal(signal.SIGALRM, alarm)
    signal.setitimer(signal.ITIMER_REAL, seconds)
    try:
        yield
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, previous)


def survive(path: Path, command: str = "check") -> tuple[str, str]:
    """Run ``tbsim check FILE`` (``run``: a 200 ms ``tbsim run``; ``run-as-written``: with the
    file's own timeout) in this process: (class, output).

    The class is one of CLEAN's values, or ``crash: <exception>`` / ``hang`` / ``exit N``.
    """
    from tbsim.cli import main

    args = {"check": ["check", str(path)], "run": ["run", str(path), "--timeout", "200", "--quiet"],
            "run-as-written": ["run", str(path), "--quiet"]}[command]
    err, out = io.StringIO(), io.StringIO()
    try:
        with _bounded(HANG_S), contextlib.redirect_stderr(err), contextlib.redirect_stdout(out):
            status = main(args)
    except Hang:
        return "hang", err.getvalue()
    except SystemExit as exc:  # argparse or an escaped sys.exit
        return f"exit {exc.code}", err.getvalue()
    except BaseException as exc:  # noqa: BLE001 - a crash is what the fuzzer looks for
        return f"crash: {type(exc).__name__}: {exc}", err.getvalue()
    text = err.getvalue() + out.getvalue()
    if status not in CLEAN:
        return f"exit {status}", text
    if "Traceback" in text and "traceback from the control system's own code" not in text:
        return "crash: traceback printed", text
    return CLEAN[status], text
