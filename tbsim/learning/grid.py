"""The paper-style bounded grid tile coder (spec §3.3): exact, collision-free, no hash table.

Each of ``num_tilings`` tilings is a regular grid over the box ``[lows, highs]`` with
``tiles_per_dim[i]`` tiles along dimension ``i``, shifted by its own offset per dimension
(``offsets="random"``: U[0, tile width) from a seeded generator, as the paper's "offset at random").
Because a shift exposes one extra tile at the edge, a bounded dimension has ``R+1`` bins per tiling;
a wrapped (periodic) dimension has exactly ``R``. Inputs outside the box are clipped to the edge
tiles. Tiling ``t`` owns the index range ``[t*cells, (t+1)*cells)``, so a state's ``num_tilings``
indices are always distinct. The paper's grid is 8×8×10×10 over 4 variables.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

import numpy as np

__all__ = ["GridTileCoder", "OFFSET_MODES"]

#: True when this module runs as its compiled extension (``grid.pxd`` types :func:`encode`):
#: there a typed loop beats numpy's calls on arrays this small; interpreted, numpy is faster.
COMPILED = not __file__.endswith(".py")
#: observations the compiled loop reads element by element (a scalar or a nested list goes the
#: numpy way, which broadcasts it as before)
_FLAT_SEQUENCES = (list, tuple, np.ndarray)

#: How the per-tiling offsets are chosen (spec §3.3).
OFFSET_MODES = ("random", "stratified", "tiles3")


class GridTileCoder:
    """Bounded grid tile coder; ``coder(observation)`` returns ``num_tilings`` feature indices.

    ``offsets`` is one of :data:`OFFSET_MODES` or an explicit ``(num_tilings, k)`` array of shifts
    in the input's own units, each in ``[0, tile width)``:

    * ``"random"`` — independent U[0, width) per tiling and dimension (DEFAULT, the paper's reading);
    * ``"stratified"`` — ``(perm_i(t) + U[0,1)) / n * width``: random but never clustered;
    * ``"tiles3"`` — tiles3's deterministic displacements ``((t*(2i+1)) mod n) / n * width``.

    Tile coordinate of input ``s_i`` in tiling ``t``:
    ``c = floor((s_i - lo_i + offset[t, i]) / width_i)``, then ``c mod R_i`` if wrapped, else
    clamped to ``[0, R_i]``. Use :meth:`out_of_bounds` to count clipped inputs (diagnostics).
    """

    kind = "grid"

    def __init__(
        self,
        lows: Sequence[float],
        highs: Sequence[float],
        tiles_per_dim: Sequence[int],
        num_tilings: int = 8,
        *,
        wrap: Sequence[bool] | None = None,
        offsets: str | np.ndarray | Sequence[Sequence[float]] = "random",
        seed: int | None = None,
    ) -> None:
        lo = np.array(lows, dtype=np.float64)
        hi = np.array(highs, dtype=np.float64)
        res = np.array(tiles_per_dim)
        k = lo.size
        if lo.ndim != 1 or hi.shape != lo.shape or res.shape != lo.shape or k == 0:
            raise ValueError("lows, highs and tiles_per_dim must be 1-D and of the same length")
        if not np.all(np.isfinite(lo)) or not np.all(np.isfinite(hi)) or np.any(hi <= lo):
            raise ValueError("every dimension needs finite bounds with low < high")
        if not np.all(res == np.round(res)) or np.any(res < 1):
            raise ValueError("tiles_per_dim must be positive integers")
        if int(num_tilings) != num_tilings or num_tilings < 1:
            raise ValueError(f"num_tilings must be a positive integer, got {num_tilings!r}")
        self.num_tilings = n = int(num_tilings)
        self.lows, self.highs = lo, hi
        self.tiles_per_dim = res.astype(np.int64)
        self.wrap = np.zeros(k, bool) if wrap is None else np.array(wrap, dtype=bool)
        if self.wrap.shape != (k,):
            raise ValueError("wrap must have one flag per dimension")
        self.widths = (hi - lo) / self.tiles_per_dim
        self.seed = seed
        if isinstance(offsets, str):
            self.offset_mode = offsets
            off = self._make_offsets(offsets, n, seed)
        else:
            self.offset_mode = "explicit"
            off = np.array(offsets, dtype=np.float64)
            if off.shape != (n, k):
                raise ValueError(f"offsets must have shape ({n}, {k}), got {off.shape}")
            if np.any(off < 0) or np.any(off >= self.widths):
                raise ValueError("every offset must lie in [0, tile width) of its dimension")
        self.offsets = off
        self.bins = np.where(self.wrap, self.tiles_per_dim, self.tiles_per_dim + 1)
        strides = np.ones(k, dtype=np.int64)
        for i in range(k - 2, -1, -1):
            strides[i] = strides[i + 1] * self.bins[i + 1]
        self.cells = int(strides[0] * self.bins[0])
        self.n_features = n * self.cells
        if self.n_features >= 2**53:
            raise ValueError("grid too large: feature indices must stay below 2**53")
        # precomputed, full-shape (n, k) constants for the per-call path: broadcasting costs more
        # than the arithmetic on arrays this small
        full = (n, k)
        self._shift = np.ascontiguousarray(off - lo)
        self._width_nk = np.ascontiguousarray(np.broadcast_to(self.widths, full))
        self._clamp_low = np.ascontiguousarray(
            np.broadcast_to(np.where(self.wrap, -np.inf, 0.0), full)
        )
        self._clamp_high = np.ascontiguousarray(
            np.broadcast_to(np.where(self.wrap, np.inf, self.tiles_per_dim.astype(float)), full)
        )
        self._any_wrap = bool(self.wrap.any())
        self._period = np.ascontiguousarray(np.broadcast_to(self.bins.astype(float), full))
        self._strides = strides.astype(np.float64)
        self._base = np.arange(n, dtype=np.float64) * self.cells
        self._buf = np.empty(full)
        self._flat = np.empty(n)
        # the same constants per dimension, for :func:`encode` (period 0: a bounded dimension)
        self._encoder = GridEncoder(self._shift, self.widths, self.tiles_per_dim.astype(float),
                                    np.where(self.wrap, self.bins.astype(float), 0.0),
                                    self._strides, self._base)

    def _make_offsets(self, mode: str, n: int, seed: int | None) -> np.ndarray:
        k = self.widths.size
        if mode == "random":
            return np.random.default_rng(seed).uniform(0.0, 1.0, (n, k)) * self.widths
        if mode == "stratified":
            rng = np.random.default_rng(seed)
            perms = np.stack([rng.permutation(n) for _ in range(k)], axis=1)
            frac = (perms + rng.uniform(0.0, 1.0, (n, k))) / n
            return np.minimum(frac, np.nextafter(1.0, 0.0)) * self.widths
        if mode == "tiles3":
            t = np.arange(n)[:, None]
            i = np.arange(k)[None, :]
            return ((t * (2 * i + 1)) % n) / n * self.widths
        raise ValueError(f"offsets must be one of {OFFSET_MODES} or an array, got {mode!r}")

    def __call__(self, observation: Sequence[float] | np.ndarray) -> np.ndarray:
        if (COMPILED and type(observation) in _FLAT_SEQUENCES
                and len(observation) == self._encoder.k
                and (type(observation) is not np.ndarray or observation.ndim == 1)):
            try:
                return self._encoder.encode(observation)
            except TypeError:  # an element that is not a number (a nested list): numpy's way
                pass
        buf = self._buf
        buf[...] = observation  # one row per tiling
        np.add(buf, self._shift, out=buf)  # s - lo + offset
        np.divide(buf, self._width_nk, out=buf)
        np.floor(buf, out=buf)
        np.maximum(buf, self._clamp_low, out=buf)
        np.minimum(buf, self._clamp_high, out=buf)
        if self._any_wrap:  # bounded dims are already in [0, R], where mod (R+1) is the identity
            np.mod(buf, self._period, out=buf)
        flat = np.dot(buf, self._strides, out=self._flat)
        flat += self._base
        return flat.astype(np.intp)

    def out_of_bounds(self, observation: Sequence[float] | np.ndarray) -> int:
        """Number of bounded inputs outside ``[low, high]`` (they share the edge tiles)."""
        s = np.asarray(observation, dtype=np.float64)
        outside = ((s < self.lows) | (s > self.highs)) & ~self.wrap
        return int(outside.sum())

    # -- persistence (see tbsim.learning.persistence) -------------------------------------------
    def coder_params(self) -> dict[str, Any]:
        """Everything that defines the encoding, offsets included (floats survive JSON exactly)."""
        return {
            "lows": self.lows.tolist(),
            "highs": self.highs.tolist(),
            "tiles_per_dim": self.tiles_per_dim.tolist(),
            "num_tilings": self.num_tilings,
            "wrap": self.wrap.tolist(),
            "offset_mode": self.offset_mode,
            "seed": self.seed,
            "offsets": self.offsets.tolist(),
        }

    def coder_arrays(self) -> dict[str, np.ndarray]:
        return {}

    def restore_arrays(self, arrays: dict[str, np.ndarray]) -> None:
        """A grid has no learned contents; nothing to restore."""

    @classmethod
    def from_saved(cls, params: dict[str, Any], arrays: dict[str, np.ndarray]) -> "GridTileCoder":
        coder = cls(
            params["lows"],
            params["highs"],
            params["tiles_per_dim"],
            params["num_tilings"],
            wrap=params["wrap"],
            offsets=np.array(params["offsets"], dtype=np.float64),
            seed=params["seed"],
        )
        coder.offset_mode = params["offset_mode"]
        return coder

    def __repr__(self) -> str:
        return (
            f"GridTileCoder(tiles_per_dim={self.tiles_per_dim.tolist()}, "
            f"num_tilings={self.num_tilings}, wrap={self.wrap.tolist()}, "
            f"offsets={self.offset_mode!r}, n_features={self.n_features})"
        )



class GridEncoder:
    """:meth:`GridTileCoder.__call__` as one loop, for the compiled build (``grid.pxd`` makes it
    an extension type whose buffers are typed once, here, not on every call). The same double
    operations as the numpy path: ``floor((s + (offset - low)) / width)``, clamped to [0, R] or
    wrapped with numpy's floating mod; the coordinates are whole numbers, so their weighted sum
    (and the tiling's base added to it) is exact in any order: the same indices bit for bit."""

    def __init__(self, shift: np.ndarray, widths: np.ndarray, top: np.ndarray,
                 period: np.ndarray, strides: np.ndarray, base: np.ndarray) -> None:
        n = shift.shape[0]
        self.n = n
        self.k = shift.shape[1]
        self.shift = np.ascontiguousarray(shift, dtype=np.float64)
        # per dimension: width, clamp top R (bounded), wrap period (0: bounded), stride
        self.dims = np.ascontiguousarray(np.stack([widths, top, period, strides]), dtype=np.float64)
        self.base = np.ascontiguousarray(base, dtype=np.float64)
        self.acc = np.zeros(n)
        self.result = np.zeros(n, dtype=np.intp)
        self.out = self.result

    def encode(self, observation: Any) -> np.ndarray:
        """The ``n`` feature indices of ``observation`` (``k`` numbers), a new intp array."""
        n = self.n
        shift = self.shift
        dims = self.dims
        acc = self.acc
        for i in range(self.k):
            s = observation[i]
            width = dims[0, i]
            top = dims[1, i]
            p = dims[2, i]
            stride = dims[3, i]
            for t in range(n):
                c = math.floor((s + shift[t, i]) / width)
                if p == 0.0:  # bounded: clamp to [0, R]
                    if c < 0.0:
                        c = 0.0
                    elif c > top:
                        c = top
                else:  # wrapped: numpy's floating mod (result has the divisor's sign)
                    m = math.fmod(c, p)
                    if m != 0.0:
                        if m < 0.0:
                            m += p
                    else:
                        m = 0.0
                    c = m
                if i == 0:
                    acc[t] = c * stride
                else:
                    acc[t] += c * stride
        out = self.out
        base = self.base
        for t in range(n):
            out[t] = int(acc[t] + base[t])
        return self.result.copy()
