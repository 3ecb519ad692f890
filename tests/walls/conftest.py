"""The trace helpers in tests/roads (and, for roads, tests/forage's world helpers) importable by name:
the suite runs against the installed tbsim, so the checkout's root is not on sys.path."""

import sys
from pathlib import Path

TESTS = Path(__file__).parent.parent
for kit in ("roads", "forage"):
    if str(TESTS / kit) not in sys.path:
        sys.path.insert(0, str(TESTS / kit))
