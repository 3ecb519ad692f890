"""Helpers beside these tests importable by name (the suite runs against the installed tbsim, so
the checkout's root is not on sys.path)."""

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).parent))
