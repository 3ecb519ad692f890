"""The compiled build's loops give what the numpy code they replace gives, bit for bit.

GridEncoder, TraceBuffers and WeightRows run compiled in the compiled build and as plain Python
under ``TBSIM_PURE_PYTHON=1``; in both, each must reproduce the numpy path's indices and values
exactly (including wrapped, clipped and negative inputs, and trace removal order).
"""

from __future__ import annotations

import numpy as np
import pytest

from tbsim.learning import GridTileCoder
from tbsim.learning.rows import WeightRows
from tbsim.learning.traces import SparseTraces, TraceBuffers


def _numpy_indices(coder: GridTileCoder, obs) -> np.ndarray:  # type: ignore[no-untyped-def]
    buf = np.empty_like(coder._buf)
    buf[...] = obs
    buf = np.floor((buf + coder._shift) / coder._width_nk)
    buf = np.minimum(np.maximum(buf, coder._clamp_low), coder._clamp_high)
    if coder._any_wrap:
        buf = np.mod(buf, coder._period)
    return (buf @ coder._strides + coder._base).astype(np.intp)


@pytest.mark.parametrize("wrap", [None, (False, True, False, True)])
@pytest.mark.parametrize("offsets", ["random", "stratified", "tiles3"])
def test_grid_encoder_matches_the_numpy_path(wrap, offsets) -> None:  # type: ignore[no-untyped-def]
    lows, highs = (0.0, -np.pi, 0.0, -np.pi), (3.2, np.pi, 0.6, np.pi)
    coder = GridTileCoder(lows, highs, (8, 8, 10, 10), 8, wrap=wrap, offsets=offsets, seed=5)
    rng = np.random.default_rng(1)
    points = rng.uniform(-8.0, 8.0, (400, 4)).tolist() + [list(lows), list(highs), [0.0] * 4]
    for obs in points:
        got = coder._encoder.encode(obs)
        assert got.dtype == np.intp
        assert got.tolist() == _numpy_indices(coder, obs).tolist()
        assert coder(obs).tolist() == got.tolist()
        assert coder(np.array(obs)).tolist() == got.tolist()


def test_weight_rows_match_numpy() -> None:
    rng = np.random.default_rng(2)
    wt = rng.normal(size=(500, 19))
    wt[3] = -0.0
    rows = WeightRows(wt.reshape(-1), 19)
    for _ in range(200):
        x = rng.integers(0, 500, 8)
        x[0] = 3
        want = np.add.reduce(wt.take(x, 0), 0).tolist()
        got = rows.column_sums(x.tolist())
        assert [v.hex() for v in got] == [v.hex() for v in want]
        flats = rows.flat_indices(x.tolist(), 7)
        assert flats == (x * 19 + 7).tolist()
        assert rows.sum_at(flats).hex() == sum(wt.reshape(-1).take(flats).tolist()).hex()


def test_trace_buffers_drop_in_the_store_order() -> None:
    """drop_slots removes victims from the top slot down, as SparseTraces._remove_slots does."""
    rng = np.random.default_rng(3)
    for _ in range(50):
        n = int(rng.integers(2, 40))
        vals = rng.uniform(-1.0, 1.0, n)
        for signed in (False, True):
            v = vals if signed else np.abs(vals)
            ref = SparseTraces()
            ref.signed = signed
            ref.set_state(np.arange(n) * 3, v, 1.0)
            threshold = 0.4
            victims = ((np.abs(v) if signed else v) < threshold).nonzero()[0]
            idx, val = ref._idx.copy(), ref._val.copy()
            pos = dict(ref._pos)
            dropped, low = TraceBuffers(idx, val).drop_slots(pos, n, threshold, signed)
            assert dropped == victims.size
            if 0 < victims.size < n:
                ref._remove_slots(victims)
                assert idx[: ref._n].tolist() == ref._idx[: ref._n].tolist()
                assert val[: ref._n].tolist() == ref._val[: ref._n].tolist()
                assert pos == ref._pos
                rest = ref._val[: ref._n]
                assert low == float((np.abs(rest) if signed else rest).min())


def test_trace_buffers_add_scaled_and_set_slots() -> None:
    rng = np.random.default_rng(4)
    idx = rng.permutation(1000)[:64].astype(np.intp)
    val = rng.uniform(0.0, 1.0, 64)
    w = rng.normal(size=1000)
    want = w.copy()
    want[idx] += 0.3 * val
    TraceBuffers(idx, val).add_scaled(w, 64, 0.3)
    assert w.tolist() == want.tolist()
    tb = TraceBuffers(np.zeros(16, np.intp), np.zeros(16))
    pos: dict[int, int] = {}
    assert tb.set_slots(pos, 0, [5, 9, 5], 0.5) == 2
    assert pos == {5: 0, 9: 1}


def test_a_scalar_observation_still_broadcasts() -> None:
    """A one-variable coder takes a bare number, as numpy's broadcasting always allowed."""
    coder = GridTileCoder([0.0], [1.0], [4], 3, seed=2)
    assert coder(0.3).tolist() == coder([0.3]).tolist() == coder(np.array([[0.3]])).tolist()
    assert coder([[0.3]]).tolist() == coder([0.3]).tolist()


FUSED_CASES = [
    ("sarsa", {"traces": "replacing"}),
    ("sarsa", {"traces": "accumulating"}),
    ("sarsa", {"traces": "none"}),
    ("sarsa", {"traces": "replacing", "stale_q_last": True, "epsilon": 0.6}),
    ("sarsa", {"traces": "replacing", "trace_capacity": 20}),
    ("watkins_q_lambda", {"traces": "replacing", "epsilon": 0.4}),
    ("watkins_q_lambda", {"traces": "accumulating", "cut_on": "post_update"}),
    ("naive_q_lambda", {"traces": "replacing"}),
    ("sarsa", {"traces": "replacing", "initial_weight": float("nan")}),
]


@pytest.mark.parametrize("name,kw", FUSED_CASES)
def test_the_fused_step_is_the_step_by_step_path(name, kw) -> None:  # type: ignore[no-untyped-def]
    """WeightRows.td_step (the compiled build's one-call step; plain Python here when pure)
    gives the same actions, TD errors, weights and traces as _values + _choose + _mark, from
    all-equal values (random tie-breaking) on, with discounts and forced actions mixed in."""
    from tbsim.learning import make_agent

    coder = GridTileCoder([0.0, 0.0], [1.0, 1.0], [4, 4], 4, seed=3)
    settings = {"alpha": 0.05, "gamma": 0.9, "lam": 0.85, "epsilon": 0.1, "seed": 11, **kw}
    agents = [make_agent(name, 5, None, coder, **settings) for _ in range(2)]
    agents[0]._fused, agents[1]._fused = True, False
    rng = np.random.default_rng(6)
    logs: list[list[object]] = [[], []]
    for episode in range(12):
        stream = rng.uniform(-0.1, 1.1, (30, 2)).tolist()
        for agent, log in zip(agents, logs):
            log.append(agent.start(stream[0]))
            for t, obs in enumerate(stream[1:]):
                discount = 0.5 if t % 7 == 3 else None
                action = 2 if t % 11 == 5 else None
                log.append(agent.step(-1.0 + 0.1 * t, obs, discount=discount, action=action))
                log.append((agent.last_td_error.hex(), agent._q_last.hex(), agent.n_traces))
            agent.end(5.0 if episode % 2 else 0.0, observation=stream[-1] if episode % 3 else None)
    assert logs[0] == logs[1]
    assert agents[0].weights.tobytes() == agents[1].weights.tobytes()
    assert agents[0].rng.bit_generator.state == agents[1].rng.bit_generator.state


def test_a_subclass_that_overrides_the_choice_keeps_its_own_method() -> None:
    """The fused step stands in for _values/_choose/_mark only while no subclass overrides
    them: a Python subclass of SarsaLambda with its own _choose is called on every step."""
    from tbsim.learning import SarsaLambda

    class AlwaysTwo(SarsaLambda):
        def _choose(self, values: list[float]) -> int:
            return 2

    coder = GridTileCoder([0.0], [1.0], [4], 2, seed=1)
    agent = AlwaysTwo(4, coder.n_features, coder, alpha=0.1, gamma=0.9, lam=0.5, epsilon=0.5,
                      seed=3)
    assert not agent._fused
    assert agent.start([0.2]) == 2
    assert [agent.step(-1.0, [0.1 * i]) for i in range(8)] == [2] * 8
