"""A run's learners: weights persist across episodes *and* across kernel trials of that run.

A kernel rebuilds its control systems for every trial, so a learner that lived in its control
system would forget everything at each trial. Learning controllers keep their agent in the run's
:class:`~tbsim.kernel.context.RunContext` (``context.learners``), under their ``learner`` name,
and find it again in the next trial. Each kernel has its own context, so two runs in one process
(two kernels, or two games of a batch in one reused worker) never share a learner.
"""

from __future__ import annotations

from typing import Any

__all__ = ["StoredLearner", "get", "items", "put"]


class StoredLearner:
    """An agent and the settings signature it was built with."""

    __slots__ = ("agent", "signature", "owner")

    def __init__(self, agent: Any, signature: dict[str, Any], owner: str) -> None:
        self.agent = agent
        self.signature = signature
        self.owner = owner


def get(context: Any, name: str) -> StoredLearner | None:
    """The learner ``name`` of the run owning ``context`` (None before its first trial)."""
    return context.learners.get(name)


def put(context: Any, name: str, learner: StoredLearner) -> None:
    context.learners[name] = learner


def items(context: Any) -> list[tuple[str, StoredLearner]]:
    """Every learner of the run, in the order they were created."""
    return list(context.learners.items())
