"""The sparse trace store against a plain dict model (spec §2.9, §4)."""

import math

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from tbsim.learning import SparseTraces

flats = st.lists(st.integers(0, 40), min_size=1, max_size=6)
ops = st.one_of(
    st.tuples(st.just("set"), flats, st.floats(0.1, 2.0)),
    st.tuples(st.just("add"), flats, st.floats(-1.0, 2.0)),
    st.tuples(st.just("remove"), flats, st.just(0.0)),
    st.tuples(st.just("decay"), st.just([]), st.sampled_from([0.0, 1e-30, 0.3, 0.837, 1.0])),
    st.tuples(st.just("clear"), st.just([]), st.just(0.0)),
)


@settings(max_examples=150, deadline=None)
@given(st.lists(ops, max_size=60), st.sampled_from([0.0, 0.01, 0.2]))
def test_store_matches_a_dict_model(sequence, zmin):
    store = SparseTraces(capacity=8)  # small, to exercise growth
    store.signed = True
    model: dict[int, float] = {}
    w_store = np.zeros(41)
    w_model = np.zeros(41)
    for op, keys, value in sequence:
        if op == "set":
            store.set_many(keys, value)
            for k in keys:
                model[k] = value
        elif op == "add":
            store.add_many(keys, value)
            for k in keys:
                model[k] = model.get(k, 0.0) + value
        elif op == "remove":
            store.remove_many(keys)
            for k in keys:
                model.pop(k, None)
        elif op == "decay":
            store.decay(value, zmin)
            if value == 0.0:
                model.clear()
            else:
                model = {k: v * value for k, v in model.items()}
                if zmin > 0:
                    model = {k: v for k, v in model.items() if abs(v) >= zmin}
        else:
            store.clear()
            model.clear()
        store.add_to(w_store, 0.5)
        for k, v in model.items():
            w_model[k] += 0.5 * v
        got = store.as_dict()
        assert set(got) == set(model)
        for k, v in model.items():
            assert math.isclose(got[k], v, rel_tol=1e-9, abs_tol=1e-300)
            assert math.isclose(store.get(k), v, rel_tol=1e-9, abs_tol=1e-300)
        np.testing.assert_allclose(w_store, w_model, rtol=1e-9, atol=1e-12)
        assert len(store) == len(model)


def test_cut_off_drops_a_replacing_trace_after_the_documented_lifetime():
    # γλ = 0.837, zmin = 0.01: a trace lives ln(0.01)/ln(0.837) ≈ 25.9, i.e. 25 decays
    store = SparseTraces()
    store.set_many([3], 1.0)
    lived = 0
    while len(store):
        store.decay(0.837, 0.01)
        lived += 1
    assert lived == math.ceil(math.log(0.01) / math.log(0.837)) == 26


def test_renormalisation_keeps_values_and_drops_underflow():
    store = SparseTraces()
    store.set_many([1], 1.0)
    for _ in range(400):  # 0.5**400 is far below the 1e-100 renormalisation point
        store.decay(0.5, 0.0)
        store.set_many([2], 1.0)
    assert store.get(2) == 1.0
    # trace 1 is 0.5**400 ~ 3.9e-121, still representable and kept with zmin = 0
    assert math.isclose(store.get(1), 0.5**400, rel_tol=1e-9)
    for _ in range(1000):
        store.decay(0.5, 0.0)
    assert store.get(1) == 0.0 and 1 not in store.as_dict()  # underflowed: no longer a trace


def test_state_round_trip_is_exact():
    a = SparseTraces()
    a.add_many([5, 9, 5], 1.0)
    a.decay(0.9, 0.0)
    a.set_many([11], 1.0)
    b = SparseTraces()
    b.set_state(*a.get_state())
    assert a.as_dict() == b.as_dict()
    w1, w2 = np.zeros(20), np.zeros(20)
    a.add_to(w1, 0.3)
    b.add_to(w2, 0.3)
    assert np.array_equal(w1, w2)


def test_clearing_removes_only_other_actions_on_the_given_features():
    store = SparseTraces()
    A = 4
    store.set_many([3 * A + 0, 3 * A + 2, 5 * A + 1, 7 * A + 3, 3 * A + 1], 1.0)
    store.remove_other_actions(np.array([3, 7]), 1, A)
    assert set(store.as_dict()) == {5 * A + 1, 3 * A + 1}
