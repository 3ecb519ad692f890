"""What every learner in ``tbsim.learning`` shares: a linear action-value function over binary
features, ε-greedy choice, sparse traces, and the start/step/end episode protocol (spec §6.1).

Weights. One row per action over the same state features (spec §2.1): ``agent.weights`` has shape
``(n_actions, n_weights)``; Q(s, a) is the sum of ``weights[a, j]`` over the active features ``j``
of ``s``. It is a transposed view of a ``(n_weights, n_actions)`` C-ordered array, so that the
values of all actions for one feature are adjacent: reading Q(s, ·) touches ``num_tilings`` cache
lines whatever the array's size. Write into the view to change the agent.

Features. ``features(observation)`` returns the active state-feature indices as a 1-D numpy
integer array (the coders in this package do); indices must lie in ``[0, n_weights)``. They are
computed once per state and shared by every action.

Step size. ``alpha`` is the step size *per active feature* (per weight): one update moves Q(s, a)
by about ``alpha * num_tilings * δ``. The usual "α" of the paper and Keepaway (``alpha_total``) is
``alpha * num_tilings``; see :func:`tbsim.learning.policy.alpha_per_weight` and
:func:`tbsim.learning.factory.make_agent`, which accepts either.

Episode protocol::

    a = agent.start(obs)                 # first observation of an episode
    a = agent.step(reward, obs)          # reward for the previous action, new observation
    agent.end(reward)                    # true terminal: no bootstrap
    agent.end(reward, observation=obs)   # time-limit truncation: bootstraps if enabled

``step`` takes an optional ``discount`` (γ^k for a k-step SMDP decision; it replaces γ in the
bootstrap and in the trace decay, which becomes γ^k·λ) and ``action`` (execute this action instead
of choosing one: replaying a recorded trajectory, demonstrations).

Exploration and ties: see :mod:`tbsim.learning.policy` (one seeded ``numpy.random.Generator`` per
agent; greedy ties broken uniformly at random). Traces: see :mod:`tbsim.learning.traces` (sparse,
cut off below ``zmin``, default 0.01; ``zmin=0`` is exact).
"""

from __future__ import annotations

import logging
from collections.abc import Callable
from typing import Any, ClassVar

import numpy as np

from tbsim.learning.persistence import load_into, save_agent
from tbsim.learning.policy import epsilon_greedy, uniform_of
from tbsim.learning.rows import COMPILED as _ROWS_COMPILED
from tbsim.learning.rows import WeightRows
from tbsim.learning.traces import SparseTraces

__all__ = ["LinearAgent", "TRACE_KINDS", "normalise_trace_kind"]

_add_reduce = np.add.reduce

log = logging.getLogger("tbsim.learning")

#: Trace types of the Sarsa/Q(λ) family (spec §2.9). "none" means λ = 0: z holds only F(s, a).
TRACE_KINDS = ("accumulating", "replacing", "replacing-clear", "none")
_TRACE_ALIASES = {
    "replacing_clear": "replacing-clear",
    "replacing_clearing": "replacing-clear",
    "replacing-clearing": "replacing-clear",
    "clearing": "replacing-clear",
}

Features = Callable[[Any], np.ndarray]


def normalise_trace_kind(kind: str) -> str:
    """Canonical trace name (accepts the spec's ``replacing_clearing`` spelling)."""
    kind = _TRACE_ALIASES.get(kind, kind)
    if kind not in TRACE_KINDS and kind != "dutch":
        raise ValueError(f"unknown trace type {kind!r}; expected one of {TRACE_KINDS}")
    return kind


def _check_unit(name: str, value: float) -> float:
    value = float(value)
    if not 0.0 <= value <= 1.0:
        raise ValueError(f"{name} must lie in [0, 1], got {value}")
    return value


class LinearAgent:
    """Base class of the TD(λ) control agents; see the module docstring for the conventions."""

    #: name used by :func:`make_agent` and in saved files
    algorithm: ClassVar[str] = "abstract"
    #: trace types this algorithm accepts
    allowed_traces: ClassVar[tuple[str, ...]] = TRACE_KINDS
    #: default cut-off below which traces are dropped (Keepaway's value; 0 = exact)
    DEFAULT_ZMIN: ClassVar[float] = 0.01

    def __init__(
        self,
        n_actions: int,
        n_weights: int,
        features: Features,
        *,
        alpha: float,
        gamma: float,
        lam: float,
        epsilon: float,
        seed: int | np.random.SeedSequence | None = None,
        traces: str = "replacing",
        zmin: float = DEFAULT_ZMIN,
        trace_capacity: int | None = None,
        bootstrap_on_truncation: bool = True,
        initial_weight: float = 0.0,
    ) -> None:
        if int(n_actions) != n_actions or n_actions < 1:
            raise ValueError(f"n_actions must be a positive integer, got {n_actions!r}")
        if int(n_weights) != n_weights or n_weights < 1:
            raise ValueError(f"n_weights must be a positive integer, got {n_weights!r}")
        if not callable(features):
            raise TypeError("features must be callable: features(observation) -> index array")
        if not (np.isfinite(alpha) and alpha >= 0):
            raise ValueError(f"alpha must be a finite non-negative number, got {alpha!r}")
        if not 0.0 <= zmin < 1.0:
            raise ValueError(f"zmin must lie in [0, 1), got {zmin!r}")
        if trace_capacity is not None and trace_capacity < 1:
            raise ValueError("trace_capacity must be a positive integer or None")
        kind = normalise_trace_kind(traces)
        if kind not in self.allowed_traces:
            raise ValueError(
                f"{type(self).__name__} does not support traces={traces!r}; "
                f"use one of {self.allowed_traces}"
            )
        self.n_actions = int(n_actions)
        self.n_weights = int(n_weights)
        self.features = features
        self._features = features  # may be wrapped by a converter, see _checked_features
        self.alpha = float(alpha)
        self.gamma = _check_unit("gamma", gamma)
        self.traces = kind
        #: λ as configured; traces="none" forces the effective λ to 0
        self.lam = _check_unit("lam", lam) if kind != "none" else 0.0
        self.epsilon = _check_unit("epsilon", epsilon)
        self.zmin = float(zmin)
        self.initial_zmin = float(zmin)
        self.trace_capacity = None if trace_capacity is None else int(trace_capacity)
        self.bootstrap_on_truncation = bool(bootstrap_on_truncation)
        self.initial_weight = float(initial_weight)
        self._wt = np.full((self.n_weights, self.n_actions), self.initial_weight)
        self._wf = self._wt.reshape(-1)  # flat view: index = feature * n_actions + action
        self._rows = WeightRows(self._wf, self.n_actions)  # the compiled build's reads of _wf
        cls = type(self)
        #: the compiled build's one-call learning step (WeightRows.td_step) stands in for
        #: _values + _choose + _mark, so only while a subclass overrides none of them
        self._fused = (_ROWS_COMPILED and kind != "replacing-clear"
                       and cls._values is LinearAgent._values
                       and cls._choose is LinearAgent._choose
                       and cls._mark is LinearAgent._mark)
        self._accumulate = kind == "accumulating"
        self.seed(seed)
        self._traces = SparseTraces()
        self._learning = True
        self._eval_epsilon = 0.0
        self._x: np.ndarray | None = None
        self._a = -1
        self._q_last = 0.0
        self._in_episode = False
        #: diagnostics: finished episodes, learning steps, last TD error, cut-off raises
        self.episodes = 0
        self.steps = 0
        self.last_td_error = 0.0
        self.zmin_raises = 0

    # -- public helpers ----------------------------------------------------------------------
    @property
    def weights(self) -> np.ndarray:
        """The ``(n_actions, n_weights)`` weights (a writable view)."""
        return self._wt.T

    @weights.setter
    def weights(self, value: np.ndarray) -> None:
        value = np.asarray(value, dtype=np.float64)
        if value.shape != (self.n_actions, self.n_weights):
            raise ValueError(f"weights must have shape {(self.n_actions, self.n_weights)}")
        self._wt[...] = value.T

    @property
    def num_active(self) -> int | None:
        """Active features per state if the coder says (its ``num_tilings``), else None."""
        n = getattr(self.features, "num_tilings", None)
        return None if n is None else int(n)

    def seed(self, seed: int | np.random.SeedSequence | None) -> None:
        """Re-seed the agent's generator (exploration and tie-breaking draws)."""
        self.rng = np.random.default_rng(seed)
        self._uniform = uniform_of(self.rng)

    def set_learning(self, on: bool, *, epsilon: float | None = None) -> None:
        """Turn learning on or off. Off: no updates, no traces, and actions are ε-greedy with
        ``epsilon`` (default 0, i.e. greedy with random tie-breaking). Switch between episodes:
        an episode started with learning off has no ``Q_last`` or traces to continue from."""
        self._learning = bool(on)
        self._eval_epsilon = 0.0 if epsilon is None else _check_unit("epsilon", epsilon)

    @property
    def learning(self) -> bool:
        return self._learning

    @property
    def in_episode(self) -> bool:
        return self._in_episode

    def q(self, observation: Any) -> np.ndarray:
        """Action values Q(observation, ·) under the current weights (a new array)."""
        x = self._checked_features(observation)
        return _add_reduce(self._wt.take(x, 0), 0)

    def q_values(self, observation: Any) -> np.ndarray:
        """Alias of :meth:`q` (the spec's name)."""
        return self.q(observation)

    def greedy_action(self, observation: Any) -> int:
        """A maximising action (ties broken with the agent's generator)."""
        return epsilon_greedy(self.q(observation).tolist(), 0.0, self._uniform)

    @property
    def n_traces(self) -> int:
        """Number of live traces."""
        return len(self._traces)

    def eligibility(self) -> dict[tuple[int, int], float]:
        """Live traces as ``{(action, feature): value}`` (diagnostics and tests)."""
        A = self.n_actions
        return {(f % A, f // A): v for f, v in self._traces.as_dict().items()}

    def hyperparameters(self) -> dict[str, Any]:
        """The configuration, as saved with the agent (JSON-serialisable)."""
        return {
            "alpha": self.alpha,
            "gamma": self.gamma,
            "lam": self.lam,
            "epsilon": self.epsilon,
            "traces": self.traces,
            "zmin": self.initial_zmin,
            "trace_capacity": self.trace_capacity,
            "bootstrap_on_truncation": self.bootstrap_on_truncation,
            "initial_weight": self.initial_weight,
        }

    def save(self, path: str, *, metadata: dict[str, Any] | None = None) -> None:
        """Write weights, coder, RNG and episode state to one ``.npz`` (atomic)."""
        save_agent(self, path, metadata=metadata)

    def load(self, path: str) -> None:
        """Restore state saved by :meth:`save` into this agent, which must match the file's
        algorithm, shape, hyperparameters and coder (else :class:`LearningFileError`)."""
        load_into(self, path)

    # -- the protocol (implemented by subclasses) --------------------------------------------
    def start(self, observation: Any, *, action: int | None = None) -> int:
        raise NotImplementedError

    def step(
        self,
        reward: float,
        observation: Any,
        *,
        discount: float | None = None,
        action: int | None = None,
    ) -> int:
        raise NotImplementedError

    def end(self, reward: float, observation: Any = None, *, discount: float | None = None) -> None:
        raise NotImplementedError

    # -- shared machinery --------------------------------------------------------------------
    def _choose(self, values: list[float]) -> int:
        """ε-greedy with random tie-breaking; the draws are those of :func:`epsilon_greedy`."""
        eps = self.epsilon if self._learning else self._eval_epsilon
        uniform = self._uniform
        if eps > 0.0 and uniform() < eps:
            return int(uniform() * len(values))
        qmax = max(values)
        if values.count(qmax) == 1:
            return values.index(qmax)
        return epsilon_greedy(values, 0.0, uniform)

    def _checked_action(self, action: int) -> int:
        a = int(action)
        if a != action or not 0 <= a < self.n_actions:
            raise ValueError(f"action must be an integer in [0, {self.n_actions}), got {action!r}")
        return a

    def _checked_features(self, observation: Any) -> np.ndarray:
        """Features of ``observation``, validated (used at episode start and by :meth:`q`).

        A coder that returns something other than a 1-D intp array is wrapped, once, by a
        converter, so the per-step path can rely on numpy integer arrays.
        """
        x = self._features(observation)
        if not (isinstance(x, np.ndarray) and x.dtype == np.intp and x.ndim == 1):
            arr = np.asarray(x)
            if arr.ndim != 1 or arr.size == 0 or arr.dtype.kind not in "iu":
                raise TypeError(
                    "features(observation) must return a non-empty 1-D array of integer indices"
                )
            raw = self.features
            self._features = lambda obs: np.asarray(raw(obs), dtype=np.intp)
            x = arr.astype(np.intp)
        if x.size == 0:
            raise ValueError("features(observation) returned no active feature")
        lo, hi = int(x.min()), int(x.max())
        if lo < 0 or hi >= self.n_weights:
            raise ValueError(
                f"feature index out of range [0, {self.n_weights}): got {lo}..{hi} "
                "(is n_weights the coder's n_features?)"
            )
        return x

    def _require_episode(self, what: str) -> None:
        if not self._in_episode:
            raise RuntimeError(f"{type(self).__name__}.{what}() called outside an episode; "
                               "call start() first")

    def _mark(self, a: int, x: np.ndarray) -> float:
        """MARK(z, a, x, kind) of spec §2.1, then the trace-capacity check.

        Returns Q(s, a) = Σ w[F(s, a)] under the current weights: the flat indices are at hand,
        and a Python sum over eight floats is cheaper than ``ndarray.sum``.
        """
        A = self.n_actions
        if _ROWS_COMPILED:
            flats = self._rows.flat_indices(x.tolist(), a)
        else:
            flat_arr = x * A
            flat_arr += a
            flats = flat_arr.tolist()
        tr = self._traces
        if self.traces == "accumulating":
            tr.add_many(flats, 1.0)
        else:
            if self.traces == "replacing-clear" and A > 1:
                tr.remove_other_actions(x, a, A)
            tr.set_many(flats, 1.0)
        if self.trace_capacity is not None and len(tr) > self.trace_capacity:
            self._enforce_capacity()
        if _ROWS_COMPILED:
            return self._rows.sum_at(flats)
        return sum(self._wf.take(flat_arr).tolist())

    def _values(self, x: np.ndarray) -> list[float]:
        """Q(s, ·) as a list: one row gather and a column sum (``take`` + ``add.reduce`` is a
        third cheaper than fancy indexing + ``ndarray.sum`` at this size, same arithmetic)."""
        if _ROWS_COMPILED:
            return self._rows.column_sums(x.tolist())
        return _add_reduce(self._wt.take(x, 0), 0).tolist()

    def _q_sa(self, x: np.ndarray, a: int) -> float:
        """Q(s, a) summed in the same order as :meth:`_mark` returns it."""
        return sum(self._wf.take(x * self.n_actions + a).tolist())

    def _enforce_capacity(self) -> None:
        """Keepaway's rule: raise zmin by 10% until the live traces fit the capacity."""
        tr = self._traces
        before = len(tr)
        while len(tr) > self.trace_capacity and self.zmin < 1.0:
            self.zmin = min(max(self.zmin, 1e-4) * 1.1, 1.0)
            self.zmin_raises += 1
            tr.drop_below(self.zmin)
        log.info("trace capacity %d reached (%d live): zmin raised to %.6g",
                 self.trace_capacity, before, self.zmin)

    def _update(self, delta: float) -> None:
        self._traces.add_to(self._wf, self.alpha * delta)

    # -- persistence hooks -------------------------------------------------------------------
    def _episode_state(self) -> dict[str, Any]:
        """JSON-able scalars of the running episode (subclasses add theirs)."""
        return {"in_episode": self._in_episode, "a": self._a, "q_last": self._q_last}

    def _restore_episode_state(self, state: dict[str, Any]) -> None:
        self._in_episode = bool(state["in_episode"])
        self._a = int(state["a"])
        self._q_last = float(state["q_last"])

    def __repr__(self) -> str:
        return (
            f"{type(self).__name__}(n_actions={self.n_actions}, n_weights={self.n_weights}, "
            f"alpha={self.alpha:g}, gamma={self.gamma:g}, lam={self.lam:g}, "
            f"epsilon={self.epsilon:g}, traces={self.traces!r})"
        )
