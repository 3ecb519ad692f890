"""What a run reports: one :class:`TrialResult` per trial, gathered in a :class:`RunResult`."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any


@dataclass
class TrialResult:
    trial: int
    steps: int
    #: kernel time of the trial's last step (ms)
    sim_time_ms: int
    #: what the world's objects report (for soccer: west, east, goals)
    report: dict[str, Any] = field(default_factory=dict)
    status: str = "ok"

    def to_json_dict(self) -> dict[str, Any]:
        out: dict[str, Any] = {}
        out.update({k: self.report[k] for k in ("west", "east") if k in self.report})
        out["steps"] = self.steps
        out["sim_time_ms"] = self.sim_time_ms
        for k, v in self.report.items():
            if k not in out:
                out[k] = v
        return out


@dataclass
class RunResult:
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
