"""Pack a ``tbsim learn`` learner file for shipping: the same arrays, zip-compressed.

``python -m tbsim.controllers.hybrid.pack SRC.npz DST.npz`` — the weights of a tile-coded agent
are mostly zeros (states training never reached), so compression shrinks the file ~50 times;
:func:`tbsim.learning.load_agent` reads both forms, bit for bit the same agent.
"""

from __future__ import annotations

import sys

import numpy as np

__all__ = ["pack", "main"]


def pack(src: str, dst: str) -> None:
    """Copy the learner file ``src`` to ``dst`` compressed (arrays and metadata unchanged)."""
    with np.load(src, allow_pickle=False) as z:
        arrays = {k: z[k] for k in z.files}
    with open(dst, "wb") as fh:
        np.savez_compressed(fh, **arrays)


def main(argv: list[str] | None = None) -> int:
    args = sys.argv[1:] if argv is None else argv
    if len(args) != 2:
        print("usage: python -m tbsim.controllers.hybrid.pack SRC.npz DST.npz", file=sys.stderr)
        return 2
    pack(args[0], args[1])
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
