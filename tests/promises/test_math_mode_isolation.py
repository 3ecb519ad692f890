"""The math mode is still switched for the whole process (a kernel activates its run's mode and
leaves it in force), so without the suite's autouse fixture (tests/conftest.py) a test calling
teams, Clay nodes or geometry directly would compute in whatever mode the previous test left.
These tests run in file order: the first leaves the other mode behind, the second sees the
fresh process's mode again."""

from __future__ import annotations

from pathlib import Path

from tbsim import dsc, jmath
from tbsim.kernel import Kernel

STOCK = Path(__file__).resolve().parents[2] / "descriptions" / "robocup.dsc"
#: jmath's mode on import, before any kernel ran
FRESH = "fast"


def test_a_kernel_leaves_its_mode_in_force_for_the_process():
    assert jmath.mode() == FRESH
    Kernel(dsc.load(STOCK), math="exact", timeout=100).run()
    assert jmath.mode() == "exact"  # the order dependence the fixture exists for
    assert jmath.atan2 is not __import__("math").atan2


def test_the_next_test_starts_in_the_fresh_mode_again():
    assert jmath.mode() == FRESH
    assert jmath.atan2 is __import__("math").atan2
