"""Reading scenario and learner settings from a control system's ``options`` (strings).

Options come from the .dsc ``dictionary`` (where the TeamBots reader writes numbers in Java double
text, so ``8`` arrives as ``"8.0"``) and from ``--set KEY=VALUE`` / ``tbsim learn`` flags. Every
bad value is a :class:`tbsim.errors.TbsimError` that names the key, the value and what was
expected, so a typo in a description file never becomes a silent default.
"""

from __future__ import annotations

import math
from collections.abc import Mapping

from tbsim.errors import OptionError, TbsimError

_TRUE = {"true", "yes", "on", "1", "1.0"}
_FALSE = {"false", "no", "off", "0", "0.0"}


class OptionReader:
    """Typed access to an options mapping; ``owner`` names who reads it, for messages."""

    def __init__(self, options: Mapping[str, str] | None, owner: str) -> None:
        self.options = dict(options or {})
        self.owner = owner

    def _fail(self, key: str, value: str, expected: str) -> TbsimError:
        return OptionError(f"option {key}={value!r} ({self.owner}): expected {expected}", key)

    def raw(self, key: str) -> str | None:
        v = self.options.get(key)
        if v is None:
            return None
        v = str(v).strip()
        return v if v != "" else None

    def has(self, key: str) -> bool:
        return self.raw(key) is not None

    def float(self, key: str, default: float, lo: float | None = None, hi: float | None = None) -> float:
        v = self.raw(key)
        if v is None:
            return default
        try:
            x = float(v)
        except ValueError:
            raise self._fail(key, v, "a number") from None
        if not math.isfinite(x):
            raise self._fail(key, v, "a finite number")
        if (lo is not None and x < lo) or (hi is not None and x > hi):
            rng = f"[{'-inf' if lo is None else lo}, {'inf' if hi is None else hi}]"
            raise self._fail(key, v, f"a number in {rng}")
        return x

    def int(self, key: str, default: int, lo: int | None = None, hi: int | None = None) -> int:
        v = self.raw(key)
        if v is None:
            return default
        try:
            x = float(v)
        except ValueError:
            raise self._fail(key, v, "an integer") from None
        if not math.isfinite(x) or x != int(x):
            raise self._fail(key, v, "an integer")
        n = int(x)
        if (lo is not None and n < lo) or (hi is not None and n > hi):
            raise self._fail(key, v, f"an integer >= {lo}" if hi is None else f"an integer in [{lo}, {hi}]")
        return n

    def bool(self, key: str, default: bool) -> bool:
        v = self.raw(key)
        if v is None:
            return default
        low = v.lower()
        if low in _TRUE:
            return True
        if low in _FALSE:
            return False
        raise self._fail(key, v, "true or false")

    def choice(self, key: str, default: str, choices: Mapping[str, str]) -> str:
        """One of ``choices`` (alias → canonical name); ``-`` and ``_`` are interchangeable."""
        v = self.raw(key)
        if v is None:
            return default
        k = v.lower().replace("-", "_")
        for alias, canonical in choices.items():
            if alias.replace("-", "_") == k:
                return canonical
        names = sorted(set(choices))
        raise self._fail(key, v, "one of " + ", ".join(names))

    def path(self, key: str) -> str | None:
        """A file name; given but empty (``--set load_weights=``) is an error, not "unset"."""
        v = self.options.get(key)
        if v is None:
            return None
        if not str(v).strip():
            raise self._fail(key, str(v), "a file name (the value is empty)")
        return str(v).strip()

    def str(self, key: str, default: str | None = None) -> str | None:
        v = self.raw(key)
        return default if v is None else v
