"""Headless batch simulation: many games in parallel, on this machine or a cluster.

``tbsim.batch.executors.run_tasks`` is the generic parallel layer (any picklable function);
the soccer layer on top (RunSpec, run_games) lives in :mod:`tbsim.batch.games`.
"""

from tbsim.batch.executors import BACKENDS, TaskOutcome, default_jobs, run_tasks

__all__ = ["BACKENDS", "TaskOutcome", "default_jobs", "run_tasks"]
