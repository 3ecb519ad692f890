"""Fuzzing the reader and loader in CI: a fixed budget and seed (derandomized Hypothesis).

Every generated or mutated file must end, in bounded time, with a documented exit status (0, 1
or 2) and no traceback of tbsim's own code. The budget is small so that CI stays under a minute;
``bench/fuzz_dsc.py`` runs the same generators for longer and counts outcomes per class.
Anything these find goes into tests/fuzz/crashers/ (see test_crashers.py).
"""

from __future__ import annotations

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from dscgen import mutants, scenes, seed_files, survive

CI = settings(derandomize=True, deadline=None, database=None, max_examples=120,
              suppress_health_check=list(HealthCheck))
SEEDS = [p.read_bytes() for p in seed_files()]


def _assert_clean(tmp_path, data: bytes, command: str) -> None:
    path = tmp_path / "fuzz.dsc"
    path.write_bytes(data)
    outcome, text = survive(path, command)
    assert outcome in ("ok", "input error", "control-system error"), (outcome, data[:2000], text[-2000:])


@CI
@given(data=scenes())
def test_grammar_aware_scenes_never_crash_check(tmp_path_factory, data):
    _assert_clean(tmp_path_factory.mktemp("g"), data, "check")


@CI
@given(data=mutants(SEEDS))
def test_mutated_real_files_never_crash_check(tmp_path_factory, data):
    _assert_clean(tmp_path_factory.mktemp("m"), data, "check")


@settings(CI, max_examples=40)
@given(data=st.one_of(scenes(), mutants(SEEDS)))
def test_generated_scenes_never_crash_a_short_run(tmp_path_factory, data):
    _assert_clean(tmp_path_factory.mktemp("r"), data, "run")


def test_the_seed_corpus_is_not_empty():
    assert len(SEEDS) >= 10
