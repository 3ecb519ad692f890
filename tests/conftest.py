"""Suite-wide rules: every test starts in the same math mode, and under ``TBSIM_REQUIRE_ALL=1`` a skip
is a failure.

* The math library (:mod:`tbsim.jmath`) is still switched for the whole process; a kernel activates
  its run's mode, but a test calling a control system or a geometry helper directly computes in
  whatever mode the previous test left. The autouse fixture below puts the mode back to the one a
  fresh process has, before and after every test, so a test's result never depends on the order.
* CI (``.ci/run``) sets ``TBSIM_REQUIRE_ALL=1``: there a test that skips because something it needs
  is missing (``../shared`` beside the checkout, a C compiler, Xvfb, tkinter, xdotool, ImageMagick,
  Chromium, a test extra) fails instead, naming what was missing. The only skips allowed are the
  ones a developer asked for through an environment variable; their reasons start with
  ``opted out:`` (e.g. ``TBSIM_QUICK_REFERENCE_GAMES=1``, ``TBSIM_NO_COMPILED_MATH=1``).
"""

from __future__ import annotations

import os
from collections.abc import Iterator

import pytest

from tbsim import jmath

#: the mode of a fresh process, before any kernel ran
PRISTINE_MATH_MODE = jmath.mode()
REQUIRE_ALL = os.environ.get("TBSIM_REQUIRE_ALL", "") not in ("", "0")
#: ``.ci/run`` sets this only when the read-only shared material is not beside the clone (it
#: cannot be installed): then skips for it alone stay skips, and the run says so loudly
ALLOW_MISSING_SHARED = os.environ.get("TBSIM_ALLOW_MISSING_SHARED", "") not in ("", "0")
OPT_OUT = "opted out:"


@pytest.fixture(autouse=True)
def _pristine_math_mode() -> Iterator[None]:
    """Start and leave every test in the mode of a fresh process."""
    jmath.use(PRISTINE_MATH_MODE)
    yield
    jmath.use(PRISTINE_MATH_MODE)


def _skip_reason(longrepr: object) -> str:
    if isinstance(longrepr, tuple) and len(longrepr) == 3:
        return str(longrepr[2])
    return str(longrepr)


def _fail_the_skip(report: pytest.TestReport | pytest.CollectReport) -> None:
    reason = _skip_reason(report.longrepr).removeprefix("Skipped: ")
    if reason.startswith(OPT_OUT):
        return
    if ALLOW_MISSING_SHARED and ("../shared" in reason or "shared spec folder" in reason):
        return
    report.outcome = "failed"
    report.longrepr = (f"TBSIM_REQUIRE_ALL=1 makes this skip a failure: {reason}\n"
                       "(install what it names, or unset TBSIM_REQUIRE_ALL to let it skip)")


@pytest.hookimpl(hookwrapper=True)
def pytest_runtest_makereport(item: pytest.Item, call: pytest.CallInfo[None]) -> Iterator[None]:
    outcome = yield
    report = outcome.get_result()
    if REQUIRE_ALL and report.skipped and not hasattr(report, "wasxfail"):
        _fail_the_skip(report)


@pytest.hookimpl(hookwrapper=True)
def pytest_make_collect_report(collector: pytest.Collector) -> Iterator[None]:
    outcome = yield
    report = outcome.get_result()
    if REQUIRE_ALL and report.skipped:
        _fail_the_skip(report)


def pytest_report_header(config: pytest.Config) -> str:
    return f"tbsim: TBSIM_REQUIRE_ALL={'1 (skips fail)' if REQUIRE_ALL else 'unset (skips allowed)'}"
