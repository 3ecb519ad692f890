"""Every input in tests/fuzz/crashers/ ends cleanly, with the error it should give."""

from __future__ import annotations

from pathlib import Path

import pytest

from dscgen import survive

HERE = Path(__file__).parent / "crashers"

#: file -> (outcome of `tbsim run` on it, the text its first error line holds after FILE:)
EXPECTED = {
    "macro-product.dsc": ("input error", ":441:1: error: macro expansion would make the text more"
                          " than 1,048,576 characters longer (here, at a use of 'big')"),
    "dictionary-in-macro-product.dsc": ("input error", ":2:850: error: macro expansion would make"),
    "infinite-ball.dsc": ("input error", ":3:53: error: object: argument 2 (x) 9999"),
    "timeout-zero.dsc": ("input error", ":1:1: error: timeout 0: a timeout that is not positive"),
    "no-timeout.dsc": ("input error", ":1:1: error: the scene sets no timeout"),
    "nul-byte.dsc": ("input error", ":2:7: error: a NUL byte: this is a binary file"),
    "utf8-name.dsc": ("input error", ":4:52: error: robot: argument 3 (x) must be a number, got"
                      " word 'quipe'"),
    "exponent-in-heading.dsc": ("input error", ":4:81: error: robot: argument 8 (visionclass) must"
                                " be a number, got word 'xFFFFFF'"),
}


#: Files that read well and fail only when run (check does not require a timeout; --timeout can give one)
RUN_ONLY = {"timeout-zero.dsc", "no-timeout.dsc"}


def test_every_crasher_has_an_expectation():
    assert sorted(p.name for p in HERE.glob("*.dsc")) == sorted(EXPECTED)


@pytest.mark.parametrize("name", sorted(EXPECTED))
@pytest.mark.parametrize("command", ["check", "run"])
def test_a_crasher_ends_cleanly_with_its_error(name, command):
    want, first = EXPECTED[name]
    if name in RUN_ONLY:
        outcome, text = survive(HERE / name, command)
        assert outcome == "ok", text  # with a timeout (run gives --timeout 200), it is fine
        command = "run-as-written"
    outcome, text = survive(HERE / name, command)
    assert outcome == want, text
    error = next(line for line in text.splitlines() if ": error: " in line)
    assert error.startswith(str(HERE / name) + first), error
