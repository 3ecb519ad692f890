"""Agents by name, with either step-size convention (spec §1.6)."""

from __future__ import annotations

import os
from typing import Any

from tbsim.learning.agent_base import Features, LinearAgent
from tbsim.learning.persistence import rebuild_agent
from tbsim.learning.policy import alpha_per_weight
from tbsim.learning.qlambda import NaiveQLambda, PengQLambda, WatkinsQLambda
from tbsim.learning.sarsa import SarsaLambda
from tbsim.learning.true_online import TrueOnlineSarsaLambda

__all__ = ["AGENT_CLASSES", "agent_class", "load_agent", "make_agent"]

#: canonical algorithm name -> class
AGENT_CLASSES: dict[str, type[LinearAgent]] = {
    cls.algorithm: cls
    for cls in (SarsaLambda, WatkinsQLambda, NaiveQLambda, PengQLambda, TrueOnlineSarsaLambda)
}

_ALIASES = {
    "sarsa": "sarsa_lambda",
    "sarsa(lambda)": "sarsa_lambda",
    "watkins": "watkins_q_lambda",
    "watkins_q": "watkins_q_lambda",
    "naive": "naive_q_lambda",
    "naive_q": "naive_q_lambda",
    "peng": "peng_q_lambda",
    "peng_q": "peng_q_lambda",
    "true_online": "true_online_sarsa_lambda",
    "true_online_sarsa": "true_online_sarsa_lambda",
}


def agent_class(name: str) -> type[LinearAgent]:
    """The class for an algorithm name (canonical, e.g. ``"watkins_q_lambda"``, or short,
    e.g. ``"watkins"``; ``-`` and ``_`` are interchangeable)."""
    key = name.strip().lower().replace("-", "_").replace(" ", "_")
    key = _ALIASES.get(key, key)
    try:
        return AGENT_CLASSES[key]
    except KeyError:
        known = ", ".join(sorted(AGENT_CLASSES))
        raise ValueError(f"unknown learning algorithm {name!r}; known: {known}") from None


def make_agent(
    name: str,
    n_actions: int,
    n_weights: int | None,
    features: Features,
    *,
    alpha: float | None = None,
    alpha_total: float | None = None,
    num_active: int | None = None,
    **kwargs: Any,
) -> LinearAgent:
    """Build an agent by algorithm name.

    Give exactly one step size: ``alpha`` (per active feature, what the classes take) or
    ``alpha_total`` (the paper's/Keepaway's α, divided by ``num_active``, the number of active
    features per state, which defaults to ``features.num_tilings``). ``n_weights=None`` takes
    ``features.n_features``. Other keywords (gamma, lam, epsilon, seed, traces, zmin, ...) go to
    the class.
    """
    cls = agent_class(name)
    if n_weights is None:
        n_weights = getattr(features, "n_features", None)
        if n_weights is None:
            raise ValueError("n_weights is required when features has no n_features attribute")
    if (alpha is None) == (alpha_total is None):
        raise ValueError("give exactly one of alpha (per weight) and alpha_total")
    if alpha is None:
        n = num_active if num_active is not None else getattr(features, "num_tilings", None)
        if n is None:
            raise ValueError("alpha_total needs num_active (features has no num_tilings)")
        alpha = alpha_per_weight(alpha_total, n)
    return cls(n_actions, n_weights, features, alpha=alpha, **kwargs)


def load_agent(path: str | os.PathLike[str], features: Features | None = None, *,
               require: dict[str, Any] | None = None) -> LinearAgent:
    """Rebuild a saved agent (see :mod:`tbsim.learning.persistence` for the file).

    ``features=None`` rebuilds the coder from the file (grid or tiles3). A given coder of a known
    kind must match the file's parameters (its IHT contents are replaced by the file's); custom
    features are taken on trust. ``require`` maps metadata keys to the values the running config
    has (for example the action set); any difference raises :class:`LearningFileError`.
    """
    return rebuild_agent(path, features, require, agent_class)
