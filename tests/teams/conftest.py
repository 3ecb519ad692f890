"""Fixtures for the stock-team tests: the exact (fdlibm) math mode, restored afterwards."""

from __future__ import annotations

import sys
from pathlib import Path

import pytest

from tbsim import jmath as jm

sys.path.insert(0, str(Path(__file__).parent))


@pytest.fixture
def exact_math():
    """Run the test with fdlibm math (the mode the §10 reference values need)."""
    before = jm.mode()
    jm.use("exact")
    yield
    jm.use(before)


def pytest_configure(config):
    config.addinivalue_line(
        "markers", "slow: whole 12 001-step games (deselect with -m 'not slow')"
    )
