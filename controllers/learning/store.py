"""The process's learners: weights persist across episodes *and* across kernel trials.

A kernel rebuilds its control systems for every trial, so a learner that lived in its control
system would forget everything at each trial. Learning controllers keep their agent here, under
their ``learner`` name, and find it again in the next trial. ``tbsim learn`` clears the store
before each run (runs are independent) and reads the agents from it afterwards.
"""

from __future__ import annotations

from typing import Any

__all__ = ["get", "put", "clear", "items", "StoredLearner"]


class StoredLearner:
    """An agent and the settings signature it was built with."""

    __slots__ = ("agent", "signature", "owner")

    def __init__(self, agent: Any, signature: dict[str, Any], owner: str) -> None:
        self.agent = agent
        self.signature = signature
        self.owner = owner


_LEARNERS: dict[str, StoredLearner] = {}


def get(name: str) -> StoredLearner | None:
    return _LEARNERS.get(name)


def put(name: str, learner: StoredLearner) -> None:
    _LEARNERS[name] = learner


def clear() -> None:
    """Forget every learner (the start of an independent run)."""
    _LEARNERS.clear()


def items() -> list[tuple[str, StoredLearner]]:
    return list(_LEARNERS.items())
