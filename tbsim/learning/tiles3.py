"""Sutton's tiles3 tile coder (Tile Coding Software 3.0beta), rewritten from its published algorithm.

Contract (spec §3.1): the caller scales every float so that one unit is one tile width; there are no
bounds and no clipping. Tiling ``t`` is displaced by ``t*(2i+1)/n`` of a tile in dimension ``i``.
Each tile's key ``(t, coord_0, ..., coord_{k-1}, *ints)`` is looked up in an index hash table
(:class:`IHT`), which hands out indices 0, 1, 2, ... in order of first sight and falls back to hashing
(collisions) only when full. Indices are identical to Sutton's tiles3, but are returned as a numpy
integer array instead of a list.

:class:`Tiles3Coder` wraps the functions as a ``features(observation)`` callable for the agents.
"""

from __future__ import annotations

import warnings
from collections.abc import Sequence
from math import floor
from typing import Any

import numpy as np

__all__ = ["IHT", "hashcoords", "tiles", "tileswrap", "Tiles3Coder", "IHTOverflowWarning"]


class IHTOverflowWarning(RuntimeWarning):
    """An :class:`IHT` is full and has started to hash keys, so different tiles now collide."""


class IHT:
    """Index hash table: maps tile keys to consecutive indices 0..size-1 in order of first sight.

    When all ``size`` indices are taken, unseen keys get ``hash(key) % size`` (a collision) and
    :attr:`overfull_count` is incremented; one :class:`IHTOverflowWarning` is issued per table.
    Weights only mean something together with the table that produced their indices, so save both.
    """

    __slots__ = ("size", "overfull_count", "dictionary")

    def __init__(self, size: int) -> None:
        if int(size) != size or size < 1:
            raise ValueError(f"IHT size must be a positive integer, got {size!r}")
        self.size = int(size)
        self.overfull_count = 0
        self.dictionary: dict[tuple[int, ...], int] = {}

    # tiles3 spelling, kept for users porting code written against it
    @property
    def overfullCount(self) -> int:  # noqa: N802 - tiles3 compatibility
        return self.overfull_count

    def count(self) -> int:
        """Number of keys that own an index."""
        return len(self.dictionary)

    def fullp(self) -> bool:
        """True once every index has been handed out (tiles3's name)."""
        return len(self.dictionary) >= self.size

    def getindex(self, key: tuple[int, ...], readonly: bool = False) -> int | None:
        """Index of ``key``: its own if seen before, else the next free one (or a hash when full).

        With ``readonly`` an unseen key gives None and the table is left unchanged.
        """
        d = self.dictionary
        index = d.get(key)
        if index is not None:
            return index
        if readonly:
            return None
        n = len(d)
        if n < self.size:
            d[key] = n
            return n
        if self.overfull_count == 0:
            warnings.warn(
                f"IHT of size {self.size} is full; tiles now share indices (collisions)",
                IHTOverflowWarning,
                stacklevel=3,
            )
        self.overfull_count += 1
        return hash(key) % self.size

    def __repr__(self) -> str:
        return f"IHT(size={self.size}, count={self.count()}, overfull_count={self.overfull_count})"


def hashcoords(coordinates: Sequence[int], table: IHT | int | None, readonly: bool = False) -> Any:
    """Index of one tile key: looked up in an IHT, hashed modulo an int, or returned raw for None."""
    key = tuple(coordinates)
    if isinstance(table, IHT):
        return table.getindex(key, readonly)
    if table is None:
        return key
    if isinstance(table, (int, np.integer)):
        return hash(key) % int(table)
    raise TypeError(f"table must be an IHT, an int or None, not {type(table).__name__}")


def _as_array(indices: list[Any], table: IHT | int | None) -> Any:
    if table is None:
        return indices  # raw keys (debugging): tuples, not indices
    # readonly lookups of unseen tiles give None; an int array cannot hold None, so they become -1
    if any(i is None for i in indices):
        return np.array([-1 if i is None else i for i in indices], dtype=np.intp)
    return np.array(indices, dtype=np.intp)


def tiles(
    iht_or_size: IHT | int | None,
    num_tilings: int,
    floats: Sequence[float],
    ints: Sequence[int] = (),
    readonly: bool = False,
) -> Any:
    """Active tile indices of one point, one per tiling, as an ``intp`` array (tiles3's ``tiles``).

    ``floats`` must already be scaled to tile widths. ``ints`` (for example an action) are appended
    to every key and do not generalise. With ``readonly=True`` unseen tiles give -1 (tiles3 gives
    None). With ``iht_or_size=None`` the raw keys are returned as a list of tuples.
    """
    n = num_tilings
    q = [floor(f * n) for f in floats]
    extras = tuple(ints)
    fast = isinstance(iht_or_size, IHT) and not readonly
    get = iht_or_size.dictionary.get if fast else None
    out = []
    for t in range(n):
        key = [t]
        shift = t  # tiling t moves by t*(2i+1) sub-tiles in dimension i
        step = 2 * t
        for qi in q:
            key.append((qi + shift) // n)  # floor division, also for negative inputs
            shift += step
        key.extend(extras)
        key = tuple(key)
        if fast:  # inline dictionary hit; getindex only for unseen keys
            index = get(key)
            out.append(iht_or_size.getindex(key) if index is None else index)
        else:
            out.append(hashcoords(key, iht_or_size, readonly))
    if fast:
        return np.array(out, dtype=np.intp)
    return _as_array(out, iht_or_size)


def tileswrap(
    iht_or_size: IHT | int | None,
    num_tilings: int,
    floats: Sequence[float],
    wrapwidths: Sequence[int | None],
    ints: Sequence[int] = (),
    readonly: bool = False,
) -> Any:
    """Like :func:`tiles`, but dimension ``i`` wraps around after ``wrapwidths[i]`` tiles.

    Scale a periodic input so that its period spans ``wrapwidths[i]`` units; a width of 0 or None
    means "do not wrap". Inputs ``x`` and ``x + period`` then share all tiles (spec §3.2).
    """
    n = num_tilings
    q = [floor(f * n) for f in floats]
    widths = list(wrapwidths) + [None] * (len(q) - len(wrapwidths))
    extras = tuple(ints)
    out = []
    for t in range(n):
        key = [t]
        shift = t
        for qi, width in zip(q, widths):
            c = (qi + shift % n) // n
            key.append(c % width if width else c)
            shift += 2 * t
        out.append(hashcoords(tuple(key) + extras, iht_or_size, readonly))
    return _as_array(out, iht_or_size)


class Tiles3Coder:
    """tiles3 as a ``features(observation)`` callable: ``scales`` per input, an owned :class:`IHT`.

    Input ``i`` is passed to tiles3 as ``(observation[i] - origin[i]) * scales[i]``; to put ``R``
    tiles across ``[lo, hi]`` use ``scales[i] = R / (hi - lo)`` (the book's Mountain Car uses
    ``origin = 0``). ``wrap_widths[i]`` (tiles after which input i wraps, 0/None for none) switches
    to :func:`tileswrap`. ``ints`` are fixed extras appended to every key. The action is not part of
    the key: agents keep one weight row per action over these state tiles (spec §2.1).
    """

    kind = "tiles3"

    def __init__(
        self,
        num_tilings: int,
        scales: Sequence[float],
        *,
        iht_size: int,
        origin: Sequence[float] | None = None,
        wrap_widths: Sequence[int | None] | None = None,
        ints: Sequence[int] = (),
    ) -> None:
        if int(num_tilings) != num_tilings or num_tilings < 1:
            raise ValueError(f"num_tilings must be a positive integer, got {num_tilings!r}")
        self.num_tilings = int(num_tilings)
        self.scales = tuple(float(s) for s in scales)
        k = len(self.scales)
        self.origin = tuple(float(o) for o in origin) if origin is not None else (0.0,) * k
        if len(self.origin) != k:
            raise ValueError("origin and scales must have the same length")
        if wrap_widths is not None and any(wrap_widths):
            if len(wrap_widths) != k:
                raise ValueError("wrap_widths and scales must have the same length")
            self.wrap_widths: tuple[int, ...] | None = tuple(int(w or 0) for w in wrap_widths)
        else:
            self.wrap_widths = None
        self.ints = tuple(int(i) for i in ints)
        self.iht = IHT(iht_size)
        self.n_features = self.iht.size

    def __call__(self, observation: Sequence[float]) -> np.ndarray:
        floats = [(o - c) * s for o, c, s in zip(observation, self.origin, self.scales)]
        if self.wrap_widths is None:
            return tiles(self.iht, self.num_tilings, floats, self.ints)
        return tileswrap(self.iht, self.num_tilings, floats, self.wrap_widths, self.ints)

    # -- persistence (see tbsim.learning.persistence) -------------------------------------------
    def coder_params(self) -> dict[str, Any]:
        """Parameters that define the encoding; a saved agent must match them to be loaded."""
        return {
            "num_tilings": self.num_tilings,
            "scales": list(self.scales),
            "origin": list(self.origin),
            "wrap_widths": None if self.wrap_widths is None else list(self.wrap_widths),
            "ints": list(self.ints),
            "iht_size": self.iht.size,
        }

    def coder_arrays(self) -> dict[str, np.ndarray]:
        """The IHT's contents: keys in index order, flattened, plus their lengths and overflow."""
        keys = sorted(self.iht.dictionary.items(), key=lambda item: item[1])
        flat = [c for key, _ in keys for c in key]
        lengths = [len(key) for key, _ in keys]
        if flat and (max(flat) > np.iinfo(np.int64).max or min(flat) < np.iinfo(np.int64).min):
            raise OverflowError("IHT key coordinate does not fit in int64; rescale the inputs")
        return {
            "iht_key_values": np.array(flat, dtype=np.int64),
            "iht_key_lengths": np.array(lengths, dtype=np.int64),
            "iht_overfull_count": np.array(self.iht.overfull_count, dtype=np.int64),
        }

    def restore_arrays(self, arrays: dict[str, np.ndarray]) -> None:
        """Replace the IHT's contents by saved ones (raises ValueError if inconsistent)."""
        values = np.asarray(arrays["iht_key_values"]).tolist()
        lengths = np.asarray(arrays["iht_key_lengths"]).tolist()
        if sum(lengths) != len(values) or any(n < 1 for n in lengths):
            raise ValueError("IHT key lengths do not add up to the stored key values")
        if len(lengths) > self.iht.size:
            raise ValueError(f"{len(lengths)} IHT keys do not fit a table of size {self.iht.size}")
        table: dict[tuple[int, ...], int] = {}
        pos = 0
        for index, n in enumerate(lengths):
            table[tuple(values[pos : pos + n])] = index
            pos += n
        if len(table) != len(lengths):
            raise ValueError("duplicate IHT keys")
        self.iht.dictionary = table
        self.iht.overfull_count = int(arrays["iht_overfull_count"])

    @classmethod
    def from_saved(cls, params: dict[str, Any], arrays: dict[str, np.ndarray]) -> "Tiles3Coder":
        coder = cls(
            params["num_tilings"],
            params["scales"],
            iht_size=params["iht_size"],
            origin=params["origin"],
            wrap_widths=params["wrap_widths"],
            ints=params["ints"],
        )
        coder.restore_arrays(arrays)
        return coder

    def __repr__(self) -> str:
        return (
            f"Tiles3Coder(num_tilings={self.num_tilings}, scales={self.scales}, "
            f"iht={self.iht!r})"
        )
