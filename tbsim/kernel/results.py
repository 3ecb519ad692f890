"""What a run reports: one :class:`TrialResult` per trial, gathered in a :class:`RunResult`.

Both are plain dataclasses; ``to_json()`` gives the text ``tbsim run --json`` prints.
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from typing import Any


@dataclass
class TrialResult:
    """One trial: its number (0-based), length, and what the world's objects reported."""

    trial: int
    steps: int
    #: kernel time of the trial's last step (ms)
    sim_time_ms: int
    #: what the world's objects report (for soccer: west, east, goals)
    report: dict[str, Any] = field(default_factory=dict)
    status: str = "ok"

    def to_json_dict(self) -> dict[str, Any]:
        """The objects' report (in the order they reported), then the trial's length."""
        out = {k: v for k, v in self.report.items() if k not in ("steps", "sim_time_ms")}
        out["steps"] = self.steps
        out["sim_time_ms"] = self.sim_time_ms
        return out

    def to_json(self) -> str:
        return json.dumps(self.to_json_dict())


@dataclass
class RunResult:
    """A run: the scene's file, the seed and math mode it ran with, and every trial."""

    file: str
    seed: int
    math: str
    trials: list[TrialResult] = field(default_factory=list)

    def to_json_dict(self) -> dict[str, Any]:
        return {
            "file": self.file,
            "seed": self.seed,
            "math": self.math,
            "trials": [t.to_json_dict() for t in self.trials],
        }

    def to_json(self) -> str:
        """The run as one JSON object (what ``tbsim run --json`` prints)."""
        return json.dumps(self.to_json_dict())
