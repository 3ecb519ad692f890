"""Learning experiments: resumable parallel runs, the paper's profiles, statistics and reports.

* :mod:`.runner` — :class:`LearningRunSpec` / :func:`execute_run`: one learning run (a kernel trial of a
  learning scenario), CSV rows as episodes finish, checkpoints for resuming;
* :mod:`.parallel` — :func:`run_specs`: many runs through :mod:`tbsim.batch.executors`, with a
  progress bar on a terminal;
* :mod:`.paper` — Leng & Lim (2011)'s experiments as configurations, the open choices and their
  documented defaults, the quick, full and smoke profiles, the paper's Table 1;
* :mod:`.analysis`, :mod:`.stats`, :mod:`.claims` — tables, learning curves, Welch tests;
* :mod:`.plots` (matplotlib, optional), :mod:`.report` — PNG figures and ``REPORT.md``;
* :mod:`.suite` — ``tbsim experiment paper``.
"""

from tbsim.experiments.runner import RunOutcome, LearningRunSpec, execute_run

__all__ = ["RunOutcome", "LearningRunSpec", "execute_run"]
