"""Under ``TBSIM_REQUIRE_ALL=1`` (set by .ci/run) the suite's conftest turns a skip into a failure
naming what was missing, at run time and at collection (a module-level ``importorskip``); only
skips whose reason starts with ``opted out:`` stay skips. Checked on a scratch suite that uses a
copy of tests/conftest.py."""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

CONFTEST = Path(__file__).resolve().parents[1] / "conftest.py"
REPO = Path(__file__).resolve().parents[2]

SCRATCH = '''
import pytest

def test_runs():
    pass

@pytest.mark.skipif(True, reason="needs ../shared: not here")
def test_needs_shared():
    pass

def test_needs_a_tool():
    pytest.skip("Xvfb is not installed")

@pytest.mark.skip(reason="opted out: TBSIM_QUICK_REFERENCE_GAMES is set")
def test_opted_out():
    pass
'''


def _scratch_suite(tmp_path: Path, require_all: str | None) -> subprocess.CompletedProcess[str]:
    shutil.copy(CONFTEST, tmp_path / "conftest.py")
    (tmp_path / "test_scratch.py").write_text(SCRATCH)
    (tmp_path / "test_missing_module.py").write_text(
        'import pytest\npytest.importorskip("no_such_module_for_tbsim_tests")\n\ndef test_x():\n    pass\n')
    env = {k: v for k, v in os.environ.items() if k != "TBSIM_REQUIRE_ALL"}
    if require_all is not None:
        env["TBSIM_REQUIRE_ALL"] = require_all
    env["PYTHONPATH"] = str(REPO) + os.pathsep + env.get("PYTHONPATH", "")
    return subprocess.run([sys.executable, "-m", "pytest", "-q", "-rA", "-p", "no:cacheprovider",
                           "--continue-on-collection-errors",
                           "--rootdir", str(tmp_path), "-c", os.devnull, str(tmp_path)],
                          cwd=tmp_path, env=env, capture_output=True, text=True, timeout=300)


@pytest.mark.parametrize("value", ["1", "yes"])
def test_required_skips_fail_and_opt_outs_skip(tmp_path, value):
    proc = _scratch_suite(tmp_path, value)
    out = proc.stdout
    assert proc.returncode == 1, out
    assert "ERROR test_scratch.py::test_needs_shared" in out  # a skip mark acts at setup: an error
    assert "FAILED test_scratch.py::test_needs_a_tool" in out
    assert "TBSIM_REQUIRE_ALL=1 makes this skip a failure: needs ../shared: not here" in out
    assert "TBSIM_REQUIRE_ALL=1 makes this skip a failure: Xvfb is not installed" in out
    assert "ERROR test_missing_module.py" in out  # a skipped module is a collection failure
    assert "SKIPPED [1] test_scratch.py" in out and "opted out: TBSIM_QUICK_REFERENCE_GAMES" in out
    assert "PASSED test_scratch.py::test_runs" in out


@pytest.mark.parametrize("value", [None, "", "0"])
def test_without_the_variable_skips_are_skips(tmp_path, value):
    proc = _scratch_suite(tmp_path, value)
    out = proc.stdout
    assert proc.returncode == 0, out
    assert "1 passed, 4 skipped" in out
