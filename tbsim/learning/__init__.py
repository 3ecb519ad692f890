"""tbsim's learning library: tile coding and the TD(λ) control family, validated and fast.

A pure library (numpy only; it imports nothing else from tbsim) on which the learning soccer
controllers of Leng & Lim (2011) are built. Specification: ``spec/learning.md``.

Tile coding
    :class:`IHT`, :func:`tiles`, :func:`tileswrap` — Sutton's tiles3, same indices;
    :class:`Tiles3Coder` — tiles3 as a ``features(observation)`` callable;
    :class:`GridTileCoder` — the paper's bounded grid (8×8×10×10), seeded random offsets, exact.

Agents (one interface, see :mod:`tbsim.learning.agent_base`)
    :class:`SarsaLambda` (traces accumulating | replacing | replacing-clear | none),
    :class:`WatkinsQLambda`, :class:`NaiveQLambda`, :class:`PengQLambda`,
    :class:`TrueOnlineSarsaLambda`; :func:`make_agent` builds one by name, with ``alpha`` per weight
    or ``alpha_total`` (= alpha × num_tilings).

Persistence
    :func:`save_agent`, :func:`load_agent`, :func:`load_into` (one ``.npz``, atomic, versioned;
    bad files raise :class:`LearningFileError`).

Validation
    :class:`MountainCar` (Sutton & Barto's, not Gymnasium's), :func:`mountain_car_coder`,
    :func:`sarsa_mountain_car_runs`; :func:`run_episode` runs any agent on a Gymnasium-style env.

Minimal use::

    coder = GridTileCoder([0, 0, -pi/2, -pi/2], [1.5, 1.5, pi/2, pi/2], [8, 8, 10, 10], 8, seed=1)
    agent = make_agent("sarsa", 19, None, coder, alpha_total=0.1, gamma=0.93, lam=0.9,
                       epsilon=0.1, seed=1, traces="replacing")
    a = agent.start(obs); a = agent.step(-1.0, obs2); agent.end(100.0)
"""

from tbsim.learning.agent_base import TRACE_KINDS, LinearAgent
from tbsim.learning.episodes import EpisodeResult, run_episode
from tbsim.learning.errors import LearningFileError
from tbsim.learning.factory import AGENT_CLASSES, agent_class, load_agent, make_agent
from tbsim.learning.grid import OFFSET_MODES, GridTileCoder
from tbsim.learning.mountain_car import MountainCar, mountain_car_coder, sarsa_mountain_car_runs
from tbsim.learning.persistence import (
    FORMAT_VERSION,
    load_into,
    read_agent_metadata,
    save_agent,
)
from tbsim.learning.policy import alpha_per_weight, alpha_total, epsilon_greedy, greedy_actions
from tbsim.learning.qlambda import NaiveQLambda, PengQLambda, WatkinsQLambda
from tbsim.learning.sarsa import SarsaLambda
from tbsim.learning.tiles3 import IHT, IHTOverflowWarning, Tiles3Coder, hashcoords, tiles, tileswrap
from tbsim.learning.traces import SparseTraces
from tbsim.learning.true_online import TrueOnlineSarsaLambda

__all__ = [
    "AGENT_CLASSES",
    "FORMAT_VERSION",
    "IHT",
    "OFFSET_MODES",
    "TRACE_KINDS",
    "EpisodeResult",
    "GridTileCoder",
    "IHTOverflowWarning",
    "LearningFileError",
    "LinearAgent",
    "MountainCar",
    "NaiveQLambda",
    "PengQLambda",
    "SarsaLambda",
    "SparseTraces",
    "Tiles3Coder",
    "TrueOnlineSarsaLambda",
    "WatkinsQLambda",
    "agent_class",
    "alpha_per_weight",
    "alpha_total",
    "epsilon_greedy",
    "greedy_actions",
    "hashcoords",
    "load_agent",
    "load_into",
    "make_agent",
    "mountain_car_coder",
    "read_agent_metadata",
    "run_episode",
    "sarsa_mountain_car_runs",
    "save_agent",
    "tiles",
    "tileswrap",
]
