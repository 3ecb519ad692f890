"""Learning-scenario tests: helpers on the path (each kernel keeps its learners in its own context)."""

from __future__ import annotations

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).parent))
