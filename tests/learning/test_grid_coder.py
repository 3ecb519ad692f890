"""Paper-style bounded grid coder (spec §3.3, §3.4, §5.2) with hand-chosen offsets."""

import numpy as np
import pytest

from tbsim.learning import GridTileCoder


def coder_1d(offsets, tiles=4, wrap=False):
    # [0, 1] with 4 tiles: width 0.25
    return GridTileCoder([0.0], [1.0], [tiles], len(offsets), wrap=[wrap],
                         offsets=np.array(offsets, dtype=float).reshape(-1, 1))


def test_sizes_of_the_paper_grids():
    shooting = GridTileCoder([0, 0, -1.6, -1.6], [1.5, 1.5, 1.6, 1.6], [8, 8, 10, 10], 8, seed=3)
    assert shooting.cells == 9 * 9 * 11 * 11 == 9801
    assert shooting.n_features == 78_408
    intercept = GridTileCoder([0, -np.pi, 0, -np.pi], [3.2, np.pi, 0.6, np.pi], [8, 8, 10, 10], 8,
                              wrap=[False, True, False, True], seed=3)
    assert intercept.cells == 9 * 8 * 11 * 10 == 7920
    assert intercept.n_features == 63_360


def test_every_state_gives_n_distinct_indices_in_their_tiling_ranges():
    c = GridTileCoder([0, 0, -1.6, -1.6], [1.5, 1.5, 1.6, 1.6], [8, 8, 10, 10], 8, seed=7)
    rng = np.random.default_rng(0)
    for _ in range(500):
        s = rng.uniform([-0.5, -0.5, -2, -2], [2, 2, 2, 2])
        x = c(s)
        assert x.dtype == np.intp and x.shape == (8,)
        assert len(set(x.tolist())) == 8
        for t, i in enumerate(x.tolist()):
            assert t * c.cells <= i < (t + 1) * c.cells


def test_hand_computed_indices():
    c = coder_1d([0.0, 0.1])
    # tiling 0: floor(s / 0.25); tiling 1: floor((s + 0.1) / 0.25); 5 bins each
    assert c([0.3]).tolist() == [1, 5 + 1]
    assert c([0.2]).tolist() == [0, 5 + 1]
    assert c([1.0]).tolist() == [4, 5 + 4]


def test_boundary_changes_exactly_the_expected_tilings():
    c = coder_1d([0.0, 0.0625, 0.125, 0.1875])
    # the tile boundary 0.5 of tiling 0 is 0.5 - 0.0625 = 0.4375 for tiling 1, 0.375 for tiling 2
    below, above = c([0.4375 - 1e-9]), c([0.4375])
    changed = [t for t in range(4) if below[t] != above[t]]
    assert changed == [1]
    below, above = c([0.5 - 1e-9]), c([0.5])
    assert [t for t in range(4) if below[t] != above[t]] == [0]


def test_clipping_maps_outside_inputs_to_the_edge_tiles():
    c = coder_1d([0.0, 0.1])
    assert c([-5.0]).tolist() == c([0.0]).tolist() == [0, 5]
    assert c([7.0]).tolist() == c([1.0]).tolist()
    assert c.out_of_bounds([7.0]) == 1 and c.out_of_bounds([0.5]) == 0


def test_wrapped_dimension():
    c = GridTileCoder([-np.pi], [np.pi], [8], 2, wrap=[True],
                      offsets=np.array([[0.0], [0.3]]))
    assert c.cells == 8
    width = 2 * np.pi / 8
    for s in (-3.0, -0.2, 0.0, 1.0, 3.1):
        assert c([s]).tolist() == c([s + 2 * np.pi]).tolist() == c([s - 4 * np.pi]).tolist()
    # tiling 1's last tile wraps onto its first: just below +pi with the shift lands in tile 0
    assert c([np.pi - 0.1]).tolist()[1] == 8 + 0
    assert c([-np.pi + width - 0.2]).tolist() == [0, 8 + 1]  # 0.3 shift crosses into tile 1
    assert c.out_of_bounds([10.0]) == 0


def test_offset_modes():
    lo, hi, res = [0.0, 0.0, 0.0, 0.0], [1.0, 2.0, 3.0, 4.0], [8, 8, 10, 10]
    widths = (np.array(hi) - np.array(lo)) / np.array(res)
    r1 = GridTileCoder(lo, hi, res, 8, seed=42)
    r2 = GridTileCoder(lo, hi, res, 8, seed=42)
    r3 = GridTileCoder(lo, hi, res, 8, seed=43)
    assert np.array_equal(r1.offsets, r2.offsets) and not np.array_equal(r1.offsets, r3.offsets)
    assert np.all(r1.offsets >= 0) and np.all(r1.offsets < widths)
    strat = GridTileCoder(lo, hi, res, 8, offsets="stratified", seed=1)
    # one offset in each eighth of a tile, per dimension
    eighth = np.floor(strat.offsets / widths * 8).astype(int)
    for i in range(4):
        assert sorted(eighth[:, i].tolist()) == list(range(8))
    t3 = GridTileCoder(lo, hi, res, 8, offsets="tiles3")
    in_eighths = np.round(t3.offsets / widths * 8).astype(int)
    assert in_eighths[1].tolist() == [1, 3, 5, 7]
    assert in_eighths[2].tolist() == [2, 6, 2, 6]
    assert in_eighths[3].tolist() == [3, 1, 7, 5]
    assert in_eighths[4].tolist() == [4, 4, 4, 4]


def test_invalid_configurations_rejected():
    with pytest.raises(ValueError):
        GridTileCoder([0.0], [0.0], [4], 2)
    with pytest.raises(ValueError):
        GridTileCoder([0.0], [1.0], [4], 2, offsets=np.array([[0.0], [0.25]]))  # == width
    with pytest.raises(ValueError):
        GridTileCoder([0.0], [1.0], [4], 2, offsets="clustered")
    with pytest.raises(ValueError):
        GridTileCoder([0.0, 0.0], [1.0], [4], 2)


def test_returned_arrays_are_fresh():
    c = coder_1d([0.0, 0.1])
    a = c([0.3])
    c([0.9])
    assert a.tolist() == [1, 6]
