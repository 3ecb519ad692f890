"""Learning-scenario tests: helpers on the path, and a clean learner store around each test."""

from __future__ import annotations

import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).parent))


@pytest.fixture(autouse=True)
def _clean_store():
    from tbsim.controllers.learning import store

    store.clear()
    yield
    store.clear()
