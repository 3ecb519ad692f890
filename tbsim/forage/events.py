"""Per-run summaries of forage pick-up events, for comparing tbsim's runs with Java's.

TeamBots' forage scenes draw from unseeded ``Math.random()`` (squiggle balls, noise schemas), so
only distributions can be compared: each run's event list (the ledger's ``events``, or the same
shape recorded from Java) is reduced to a few numbers per horizon, and two sets of runs are
compared number by number with rank tests (:mod:`tbsim.rank_tests`).

A run with timeout ``H`` ms is exactly the first ``H`` ms of a longer run (the timeout only ends
the trial), so one long run gives the summaries of every shorter horizon.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass
from typing import Any

from tbsim.rank_tests import TestResult, fisher_exact, mann_whitney

__all__ = ["EARLY_MS", "Comparison", "compare", "summarise"]

#: a pick-up this early (ms) counts as an "early grab" (a squiggle ball driving into a robot)
EARLY_MS = 2000
#: the object classes whose deliveries are counted separately
CLASSES = ("AttractorSim", "SquiggleBallSim")


def summarise(events: Iterable[Mapping[str, Any]], horizon_ms: int) -> dict[str, float]:
    """The numbers compared for one run up to ``horizon_ms`` (inclusive, as a run with that
    timeout ends): first pick-up time (``horizon + 1`` if none: ranks last), pick-ups, whether one
    came within 2 s, and deliveries per class."""
    first = horizon_ms + 1
    picks = 0
    delivered = {c: 0 for c in CLASSES}
    for e in events:
        t = e["t_ms"]
        if t > horizon_ms:
            continue
        if e["event"] == "pick_up":
            picks += 1
            first = min(first, t)
        elif e.get("delivered") and e["class"] in delivered:
            delivered[e["class"]] += 1
    out: dict[str, float] = {
        "first_pickup_ms": first,
        "pickups": picks,
        "early_grab": 1 if first <= EARLY_MS else 0,
    }
    for c in CLASSES:
        out[f"delivered_{c}"] = delivered[c]
    return out


@dataclass(frozen=True)
class Comparison:
    """One number of two sets of runs: their means, the test used and its result."""

    name: str
    mean_a: float
    mean_b: float
    test: str
    result: TestResult


#: numbers whose spread is compared too (a rank test on distances from the pooled median)
SPREAD = ("first_pickup_ms",)


def _median(values: Sequence[float]) -> float:
    v = sorted(values)
    n = len(v)
    return v[n // 2] if n % 2 else (v[n // 2 - 1] + v[n // 2]) / 2


def compare(a: Sequence[Mapping[str, float]], b: Sequence[Mapping[str, float]]) -> list[Comparison]:
    """Every number of :func:`summarise` for runs ``a`` against runs ``b``: Fisher's exact test
    for the early-grab proportion, Mann-Whitney U for the rest, and for the first pick-up time
    also Mann-Whitney U of the distances from the pooled median (equal timing in every run,
    as one seed's stream repeated, shows as a spread that is too small)."""
    out = []
    for name in a[0]:
        xs = [r[name] for r in a]
        ys = [r[name] for r in b]
        if name in SPREAD:
            med = _median(xs + ys)
            dx = [abs(x - med) for x in xs]
            dy = [abs(y - med) for y in ys]
            out.append(Comparison(f"{name} spread", sum(dx) / len(dx), sum(dy) / len(dy),
                                  "Mann-Whitney U", mann_whitney(dx, dy)))
        if name == "early_grab":
            res = fisher_exact(int(sum(xs)), len(xs), int(sum(ys)), len(ys))
            test = "Fisher"
        else:
            res = mann_whitney(xs, ys)
            test = "Mann-Whitney U"
        out.append(Comparison(name, sum(xs) / len(xs), sum(ys) / len(ys), test, res))
    return out
