"""Environment tests. Each module skips itself when its extra (Gymnasium, PettingZoo) is missing."""

from __future__ import annotations

import pytest


@pytest.fixture(autouse=True)
def _clean_store():
    """The native runs the tests compare with keep their learners in the process store."""
    from tbsim.controllers.learning import store

    store.clear()
    yield
    store.clear()
