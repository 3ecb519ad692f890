"""Headless batch simulation: many games in parallel, on this machine or on a cluster.

* :func:`run_games` (``RunSpec`` in, ``GameResult`` out, as games finish) is the Python API
  behind ``tbsim batch`` and ``tbsim tournament``; see :mod:`tbsim.batch.games`.
* :func:`run_tasks` is the generic parallel layer underneath (any module-level function), with
  the process, dask and ray backends and the per-task wall-time limit; see
  :mod:`tbsim.batch.executors`.
* :func:`summarise` / :func:`standings` turn results into means with 95% intervals and tables.
"""

from tbsim.batch.executors import BACKENDS, TaskOutcome, default_jobs, run_tasks
from tbsim.batch.games import play, prepare, run_games
from tbsim.batch.specs import GameResult, RunSpec, parse_seeds, with_teams
from tbsim.batch.stats import standings, summarise

__all__ = [
    "BACKENDS", "GameResult", "RunSpec", "TaskOutcome", "default_jobs", "parse_seeds", "play",
    "prepare", "run_games", "run_tasks", "standings", "summarise", "with_teams",
]
