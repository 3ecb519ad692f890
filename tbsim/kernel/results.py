"""What a run reports: one :class:`TrialResult` per trial, gathered in a :class:`RunResult`.

Both are plain dataclasses; ``to_json()`` gives the text ``tbsim run --json`` prints.
"""

from __future__ import annotations

import html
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
    #: the run's HTML replay when it was recorded (``tbsim run --record x.html``), else None
    replay: Any = field(default=None, repr=False, compare=False)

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

    def _repr_html_(self) -> str:
        """Jupyter's view: the replay (if the run was recorded), then one table row per trial
        with what the world's objects reported."""
        keys: list[str] = []
        for t in self.trials:
            keys += [k for k in t.to_json_dict() if k not in keys and k not in ("steps", "sim_time_ms")]
        head = "".join(f"<th>{html.escape(k)}</th>" for k in ["trial", *keys, "steps", "simulated"])
        rows = []
        for t in self.trials:
            d = t.to_json_dict()
            cells = [str(t.trial + 1), *(_cell(d.get(k, "")) for k in keys), str(t.steps),
                     f"{t.sim_time_ms / 1000:g} s"]
            rows.append("<tr>" + "".join(f"<td>{html.escape(c)}</td>" for c in cells) + "</tr>")
        caption = html.escape(f"{self.file}: seed {self.seed}, {self.math} math")
        table = (f"<table><caption>{caption}</caption><thead><tr>{head}</tr></thead>"
                 f"<tbody>{''.join(rows)}</tbody></table>")
        shown = getattr(self.replay, "_repr_html_", None)
        return (shown() if shown is not None else "") + table


def _cell(value: Any) -> str:
    """A report value as table text: lists (a soccer game's goals) joined, numbers as Python prints them."""
    if isinstance(value, (list, tuple)):
        nested = any(isinstance(v, (list, tuple)) for v in value)
        return ("; " if nested else " ").join(_cell(v) for v in value)
    return str(value)
