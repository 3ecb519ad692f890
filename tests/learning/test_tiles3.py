"""tiles3-compatible coder: the golden values and checks of spec §5.2 and the pitfalls of §3.5."""

import warnings

import numpy as np
import pytest

from tbsim.learning import IHT, IHTOverflowWarning, Tiles3Coder, tiles, tileswrap


def test_golden_sequence_on_a_fresh_table():
    iht = IHT(1024)
    assert tiles(iht, 8, [3.6, 7.21]).tolist() == [0, 1, 2, 3, 4, 5, 6, 7]
    assert tiles(iht, 8, [3.7, 7.21]).tolist() == [0, 1, 2, 8, 4, 5, 6, 7]
    assert tiles(iht, 8, [4, 7]).tolist() == [9, 10, 11, 8, 4, 12, 6, 7]
    assert tiles(iht, 8, [-37.2, 7]).tolist() == [13, 14, 15, 16, 17, 18, 19, 20]
    assert iht.overfull_count == 0
    assert iht.overfullCount == 0
    assert iht.count() == 21


def test_returns_numpy_int_arrays():
    out = tiles(IHT(64), 4, [0.3, 1.2])
    assert isinstance(out, np.ndarray) and out.dtype == np.intp and out.shape == (4,)


def test_wrap_period_gives_the_same_tiles():
    iht = IHT(64)
    assert tileswrap(iht, 4, [0.0], [10]).tolist() == tileswrap(iht, 4, [10.0], [10]).tolist()
    # and a point inside the period is different
    assert tileswrap(iht, 4, [5.0], [10]).tolist() != tileswrap(iht, 4, [0.0], [10]).tolist()


def test_wrapped_dimension_has_exactly_width_tiles_per_tiling():
    coords = {tuple(k) for x in np.linspace(-20, 20, 801)
              for k in tileswrap(None, 4, [x], [10])}
    for t in range(4):
        assert len({c for c in coords if c[0] == t}) == 10


def test_one_input_four_tilings():
    iht = IHT(64)
    a = tiles(iht, 4, [0.0]).tolist()
    assert tiles(iht, 4, [0.125]).tolist() == a
    c = tiles(iht, 4, [0.25]).tolist()
    assert c[:3] == a[:3] and c[3] != a[3]


def test_displacement_table_for_eight_tilings_and_four_inputs():
    # raw keys (table None) expose the coordinates. Tiling t is displaced by (t*(2i+1) mod 8)/8
    # of a tile in dimension i, so its first tile boundary above 0 sits at 1 - that displacement;
    # the coordinate steps up by one exactly there and nowhere else in [0, 1).
    expected = {1: (1, 3, 5, 7), 2: (2, 6, 2, 6), 3: (3, 1, 7, 5), 4: (4, 4, 4, 4)}
    for t, offsets in expected.items():
        for i, eighths in enumerate(offsets):
            boundary = 1.0 - eighths / 8.0
            below = [0.0] * 4
            at = [0.0] * 4
            below[i] = boundary - 1e-9
            at[i] = boundary
            step = tiles(None, 8, at)[t][1 + i] - tiles(None, 8, below)[t][1 + i]
            assert step == 1
            assert tiles(None, 8, [0.0] * 4)[t][1 + i] == tiles(None, 8, below)[t][1 + i]


def test_floor_not_truncation_for_negative_inputs():
    keys = tiles(None, 1, [-0.5])
    assert keys[0] == (0, -1)


def test_ints_are_appended_and_do_not_generalise():
    iht = IHT(256)
    a0 = tiles(iht, 8, [1.0, 2.0], [0]).tolist()
    a1 = tiles(iht, 8, [1.0, 2.0], [1]).tolist()
    assert not set(a0) & set(a1)
    assert tiles(None, 2, [1.0], [7, 9])[0] == (0, 1, 7, 9)


def test_overflow_warns_once_and_counts():
    iht = IHT(4)
    tiles(iht, 4, [0.0])
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        out = tiles(iht, 4, [10.0])
        tiles(iht, 4, [20.0])
    assert iht.overfull_count == 8
    assert sum(issubclass(w.category, IHTOverflowWarning) for w in caught) == 1
    assert all(0 <= i < 4 for i in out.tolist())
    assert iht.fullp()


def test_hashed_mode_with_an_integer_table():
    out = tiles(1000, 4, [1.5, -2.5])
    assert out.tolist() == [hash(k) % 1000 for k in tiles(None, 4, [1.5, -2.5])]


def test_readonly_lookup_of_unseen_tiles_gives_minus_one_and_leaves_table():
    iht = IHT(64)
    tiles(iht, 4, [0.0])
    out = tiles(iht, 4, [5.0], readonly=True)
    assert out.tolist() == [-1, -1, -1, -1]
    assert iht.count() == 4


def test_bad_sizes_rejected():
    with pytest.raises(ValueError):
        IHT(0)
    with pytest.raises(TypeError):
        tiles("x", 4, [0.0])


def test_tiles3_coder_scales_and_keys_state_only():
    coder = Tiles3Coder(8, (8 / 1.7, 8 / 0.14), iht_size=4096)
    x = coder((-0.5, 0.01))
    assert x.tolist() == list(range(8))
    ref = tiles(IHT(4096), 8, [-0.5 * (8 / 1.7), 0.01 * (8 / 0.14)])
    assert x.tolist() == ref.tolist()
    assert coder.n_features == 4096


def test_tiles3_coder_wraps_when_asked():
    coder = Tiles3Coder(4, (10 / (2 * np.pi),), iht_size=64, wrap_widths=(10,))
    assert coder((0.1,)).tolist() == coder((0.1 + 2 * np.pi,)).tolist()
