"""Sparse eligibility traces: only live (non-zero) traces are stored, so a step's cost depends on
how many traces are alive, never on the size of the weight array (spec §4).

Layout. Slots ``0..n-1`` of two numpy arrays hold the live traces: ``idx`` (the flat weight index
``feature * n_actions + action``) and ``val``; a dict ``pos`` maps a flat index to its slot, so set,
add and remove are O(1), and removal swaps the last slot in. The update ``w[idx] += step * z`` is one
fancy-indexed add (indices are unique).

Lazy decay. The true trace is ``val * scale``. Decaying every trace by ``f`` multiplies only the
scalar ``scale``; a newly marked value is stored divided by ``scale``. When ``scale`` falls below
1e-100 the stored values are renormalised. A decay factor of exactly 0 (λ = 0, or γ = 0) empties
the store.

Cut-off. After each decay, traces with ``|z| < zmin`` are dropped (spec §2.9's ``zmin``; 0 keeps
every non-zero trace and is exact). The store keeps a lower bound on the smallest stored magnitude so
that it scans for victims only when one can exist.
"""

from __future__ import annotations

from collections.abc import Iterable

import numpy as np

__all__ = ["SparseTraces"]

_RENORMALISE_BELOW = 1e-100

#: True when this module runs as its compiled extension (``traces.pxd`` types the loops at the
#: end of this file): typed loops over the buffers then replace numpy's calls on tiny arrays.
COMPILED = not __file__.endswith(".py")


class SparseTraces:
    """A set of (flat index -> trace value) pairs with O(1) marking and O(live) update and decay."""

    __slots__ = ("_idx", "_val", "_buffers", "_pos", "_n", "_scale", "_low", "signed")

    def __init__(self, capacity: int = 256) -> None:
        self._idx = np.zeros(max(int(capacity), 8), dtype=np.intp)
        self._val = np.zeros(max(int(capacity), 8), dtype=np.float64)
        self._buffers = TraceBuffers(self._idx, self._val)
        self._pos: dict[int, int] = {}
        self._n = 0
        self._scale = 1.0
        self._low = float("inf")  # lower bound on |stored value| over live slots
        #: set when values may be negative (dutch traces); the cut-off then uses |z|
        self.signed = False

    def __len__(self) -> int:
        return self._n

    def clear(self) -> None:
        """Drop every trace (start or end of an episode, Watkins's cut, λ = 0)."""
        self._pos.clear()
        self._n = 0
        self._scale = 1.0
        self._low = float("inf")

    # -- marking -----------------------------------------------------------------------------
    def _insert(self, flat: int, stored: float) -> None:
        n = self._n
        if n == self._idx.size:
            self._grow()
        self._idx[n] = flat
        self._val[n] = stored
        self._pos[flat] = n
        self._n = n + 1

    def set_many(self, flats: Iterable[int], value: float) -> None:
        """Replacing traces: ``z[f] = value`` for every ``f``."""
        stored = value / self._scale
        if type(flats) is not list:
            flats = list(flats)
        while self._n + len(flats) > self._idx.size:  # room for every flat, new or not
            self._grow()
        self._n = self._buffers.set_slots(self._pos, self._n, flats, stored)
        a = abs(stored)
        if a < self._low:
            self._low = a

    def _grow(self) -> None:
        n = self._idx.size
        self._idx = np.concatenate([self._idx, np.zeros(n, dtype=np.intp)])
        self._val = np.concatenate([self._val, np.zeros(n, dtype=np.float64)])
        self._buffers = TraceBuffers(self._idx, self._val)

    def add_many(self, flats: Iterable[int], value: float) -> None:
        """Accumulating (and dutch) traces: ``z[f] += value`` for every ``f`` (repeats add twice)."""
        stored = value / self._scale
        pos = self._pos
        low = self._low
        for f in flats:
            slot = pos.get(f)
            if slot is None:
                self._insert(f, stored)
                new = stored
            else:
                new = self._val[slot] + stored
                self._val[slot] = new
            a = abs(new)
            if a < low:
                low = a
        self._low = low

    def remove_many(self, flats: Iterable[int]) -> None:
        """Forget the traces of ``flats`` (those not stored are ignored)."""
        pos = self._pos
        for f in flats:
            slot = pos.pop(f, None)
            if slot is not None:
                self._remove_slot(slot, f)

    def remove_other_actions(self, features: np.ndarray, action: int, n_actions: int) -> None:
        """Clearing: forget the traces of every action but ``action`` on ``features`` (flat
        index = feature * n_actions + action). One vectorised pass over the live traces, cheaper
        than probing all (n_actions - 1) * len(features) candidates one by one."""
        n = self._n
        if n == 0:
            return
        live = self._idx[:n]
        feature = live // n_actions
        hit = (feature[:, None] == features[None, :]).any(axis=1)
        hit &= (live - feature * n_actions) != action
        victims = hit.nonzero()[0]
        if victims.size:
            self._remove_slots(victims)

    def _remove_slots(self, victims: np.ndarray) -> None:
        """Swap-remove the given slots (ascending array); the last slot is never a victim when
        they are processed in descending order."""
        idx, val, pos = self._idx, self._val, self._pos
        for slot in reversed(victims.tolist()):
            last = self._n - 1
            del pos[int(idx[slot])]
            if slot != last:
                moved = int(idx[last])
                idx[slot] = moved
                val[slot] = val[last]
                pos[moved] = slot
            self._n = last

    def _remove_slot(self, slot: int, flat: int) -> None:
        last = self._n - 1
        if slot != last:
            moved = int(self._idx[last])
            self._idx[slot] = moved
            self._val[slot] = self._val[last]
            self._pos[moved] = slot
        self._n = last

    # -- reading -----------------------------------------------------------------------------
    def get(self, flat: int) -> float:
        """Trace value of ``flat`` (0.0 if not stored)."""
        slot = self._pos.get(flat)
        return 0.0 if slot is None else float(self._val[slot]) * self._scale

    def sum_over(self, flats: Iterable[int]) -> float:
        """Σ z[f] over ``flats`` (repeats count twice), as dutch traces need."""
        pos, val = self._pos, self._val
        total = 0.0
        for f in flats:
            slot = pos.get(f)
            if slot is not None:
                total += val[slot]
        return float(total) * self._scale

    def items(self) -> tuple[np.ndarray, np.ndarray]:
        """Copies of the live (flat indices, true values), in storage order."""
        n = self._n
        return self._idx[:n].copy(), self._val[:n] * self._scale

    def as_dict(self) -> dict[int, float]:
        """Live traces as ``{flat index: value}`` (diagnostics and tests)."""
        idx, val = self.items()
        return dict(zip(idx.tolist(), val.tolist()))

    # -- the per-step operations -------------------------------------------------------------
    def add_to(self, flat_weights: np.ndarray, step: float) -> None:
        """``w += step * z`` over the live traces (``flat_weights`` is the flat weight view)."""
        n = self._n
        if n and step != 0.0:
            if COMPILED:
                self._buffers.add_scaled(flat_weights, n, step * self._scale)
                return
            idx = self._idx[:n]
            flat_weights[idx] += (step * self._scale) * self._val[:n]

    def decay(self, factor: float, zmin: float) -> None:
        """``z *= factor``, then drop traces with ``|z| < zmin`` (``factor == 0`` clears)."""
        if self._n == 0:
            self._scale = 1.0
            return
        if factor == 0.0:
            self.clear()
            return
        scale = self._scale * factor
        if scale < _RENORMALISE_BELOW:
            self._renormalise(scale)
            scale = 1.0
        self._scale = scale
        if zmin > 0.0:
            threshold = zmin / scale
            if self._low < threshold:
                self.drop_below(zmin)

    def _renormalise(self, scale: float) -> None:
        n = self._n
        self._val[:n] *= scale
        self._scale = 1.0
        # values that underflowed to exactly zero are no longer traces
        mags = np.abs(self._val[:n])
        self._low = float(mags.min()) if n else float("inf")
        if self._low == 0.0:
            self._drop_stored_below(np.nextafter(0.0, 1.0))

    def drop_below(self, zmin: float) -> int:
        """Drop every trace with ``|z| < zmin``; returns how many were dropped."""
        if self._n == 0:
            return 0
        return self._drop_stored_below(zmin / self._scale)

    def _drop_stored_below(self, threshold: float) -> int:
        n = self._n
        if COMPILED:
            dropped, low = self._buffers.drop_slots(self._pos, n, threshold, self.signed)
            if dropped == n:
                self.clear()
            else:
                self._n = n - dropped
                self._low = low
            return dropped
        val = self._val[:n]
        mags = np.abs(val) if self.signed else val
        victims = (mags < threshold).nonzero()[0]  # flatnonzero costs 4x more on small arrays
        if victims.size == 0:
            self._low = float(mags.min())
            return 0
        if victims.size == n:
            self.clear()
            return n
        self._remove_slots(victims)
        rest = self._val[: self._n]
        self._low = float((np.abs(rest) if self.signed else rest).min())
        return int(victims.size)

    # -- persistence -------------------------------------------------------------------------
    def get_state(self) -> tuple[np.ndarray, np.ndarray, float]:
        """(flat indices, stored values, scale): restoring these reproduces the store bit for bit."""
        n = self._n
        return self._idx[:n].copy(), self._val[:n].copy(), self._scale

    def set_state(self, idx: np.ndarray, stored: np.ndarray, scale: float) -> None:
        idx = np.asarray(idx, dtype=np.intp)
        stored = np.asarray(stored, dtype=np.float64)
        if idx.shape != stored.shape or idx.ndim != 1:
            raise ValueError("trace indices and values must be 1-D arrays of the same length")
        if len(set(idx.tolist())) != idx.size:
            raise ValueError("duplicate trace indices")
        n = idx.size
        cap = max(self._idx.size, n)
        self._idx = np.zeros(cap, dtype=np.intp)
        self._val = np.zeros(cap, dtype=np.float64)
        self._idx[:n] = idx
        self._val[:n] = stored
        self._buffers = TraceBuffers(self._idx, self._val)
        self._pos = {f: slot for slot, f in enumerate(idx.tolist())}
        self._n = n
        self._scale = float(scale)
        self._low = float(np.abs(stored).min()) if n else float("inf")



class TraceBuffers:
    """The store's per-step loops, for the compiled build: ``traces.pxd`` makes this an extension
    type whose index and value buffers (and the last weight array) are typed once, not on every
    call. Each loop does the same operations, in the same order, as the numpy code it replaces
    in :class:`SparseTraces`."""

    def __init__(self, idx: np.ndarray, val: np.ndarray) -> None:
        self.idx = idx
        self.val = val
        self.weights = None
        self.w = np.zeros(1)

    def set_slots(self, pos: dict[int, int], n: int, flats: list[int], stored: float) -> int:
        """``z[f] = stored`` in the slots (room for every flat is made by the caller); returns
        the new n."""
        idx = self.idx
        val = self.val
        for f in flats:
            slot = pos.get(f)
            if slot is None:
                idx[n] = f
                val[n] = stored
                pos[f] = n
                n += 1
            else:
                val[slot] = stored
        return n

    def add_scaled(self, weights: np.ndarray, n: int, c: float) -> None:
        """``weights[idx[:n]] += c * val[:n]`` (the indices are distinct: element by element)."""
        if weights is not self.weights:
            self.w = weights
            self.weights = weights
        w = self.w
        idx = self.idx
        val = self.val
        for slot in range(n):
            j = idx[slot]
            w[j] = w[j] + c * val[slot]

    def drop_slots(self, pos: dict[int, int], n: int, threshold: float,
                   signed: bool) -> tuple[int, float]:
        """Swap-remove the slots whose (absolute, if ``signed``) value is below ``threshold``, in
        descending slot order as :meth:`SparseTraces._remove_slots` does; returns (how many,
        the smallest magnitude left). When every slot is a victim nothing changes (the caller
        clears)."""
        idx = self.idx
        val = self.val
        count = 0
        low = float("inf")
        for slot in range(n):
            a = abs(val[slot]) if signed else val[slot]
            if a < threshold:
                count += 1
            elif a < low:
                low = a
        if count == 0 or count == n:
            return count, low
        last = n - 1
        for slot in range(n - 1, -1, -1):
            a = abs(val[slot]) if signed else val[slot]
            if a < threshold:
                del pos[idx[slot]]
                if slot != last:
                    moved = idx[last]
                    idx[slot] = moved
                    val[slot] = val[last]
                    pos[moved] = slot
                last -= 1
        return count, low
