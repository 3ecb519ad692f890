"""Helpers for the hybrid-team tests: short games through the public API."""

from __future__ import annotations

from typing import Any

import tbsim
from tbsim.experiments.team import shipped_description

ROBOCUP = shipped_description("robocup.dsc")


def kernel(west: str = "HybridTeam", east: str = "GoToBall", seed: int = 1,
           seconds: float = 10.0, **options: Any):  # type: ignore[no-untyped-def]
    """A kernel for a robocup.dsc game of ``seconds`` simulated seconds."""
    return tbsim.make_kernel(ROBOCUP, seed=seed, timeout=int(seconds * 1000), west=west,
                             east=east, options={k: str(v) for k, v in options.items()})


def board(k: Any, side: str):  # type: ignore[no-untyped-def]
    return k.context.shared_state(f"tbsim.controllers.hybrid:{side}")["board"]


def game(**kw: Any) -> tuple[Any, Any]:
    """Play a game; (result, kernel)."""
    k = kernel(**kw)
    return k.run(), k
