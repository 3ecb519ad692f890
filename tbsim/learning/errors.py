"""Errors of the learning library.

``tbsim.learning`` is a pure library (numpy only) and must not import the rest of tbsim, so it cannot
raise :class:`tbsim.errors.TbsimError`. A saved-agent file that cannot be used raises
:class:`LearningFileError` instead; callers such as the ``tbsim learn`` command can catch it and
report it as a user error.
"""

from __future__ import annotations


class LearningFileError(ValueError):
    """A saved agent file is missing, corrupt, truncated, of an unknown format version, or does not
    match the agent or coder it is being loaded into. The message names the file and the problem."""

    def __init__(self, path: object, problem: str) -> None:
        self.path = str(path)
        self.problem = problem
        super().__init__(f"{self.path}: {problem}")
