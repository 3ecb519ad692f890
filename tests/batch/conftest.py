"""Shared fixtures: a module of small task functions importable by spawned worker processes."""

from __future__ import annotations

import importlib
import sys
import textwrap

import pytest

TASKS_SOURCE = textwrap.dedent('''
    import os, time

    def square(x):
        return x * x

    def fail_on_three(x):
        if x == 3:
            raise ValueError("three is not allowed")
        return x

    def sleep_then_echo(x):
        seconds, value = x
        time.sleep(seconds)
        return value

    def die_hard(x):
        if x == 1:
            os._exit(7)
        return x

    def mixed(x):
        """("echo", value), ("sleep", seconds) or ("raise", message)."""
        what, arg = x
        if what == "sleep":
            time.sleep(arg)
        if what == "raise":
            raise ValueError(arg)
        return arg

    def pid_of_worker(x):
        return os.getpid()
''')


@pytest.fixture()
def tasks_module(tmp_path, monkeypatch):
    """A throwaway module on sys.path (spawned workers inherit sys.path)."""
    (tmp_path / "batch_demo_tasks.py").write_text(TASKS_SOURCE)
    monkeypatch.syspath_prepend(str(tmp_path))
    sys.modules.pop("batch_demo_tasks", None)
    mod = importlib.import_module("batch_demo_tasks")
    yield mod
    sys.modules.pop("batch_demo_tasks", None)
