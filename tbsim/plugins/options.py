"""Option declarations: which ``dictionary`` / ``--set`` keys a class reads, with type and default.

A control system or simulated object declares the options it reads as a class attribute, so that
``tbsim check`` and ``tbsim run`` can catch a misspelt key (``dictionary alpah 0.1`` would else be
silently ignored) and a value of the wrong type before anything runs::

    class Striker(ControlSystem):
        declared_options = (
            Option("aggression", "float", 0.5, "how far up the field to play", lo=0.0, hi=1.0),
        )

``declared_options = ()`` says "reads no option". A class without the attribute (``None``, the
default of every base class) is *undeclared*: nothing can be said about the keys it may read,
so a key is reported as read by nothing only when every class of a scene declares its options.
The attribute is inherited like any other: a subclass that reads more must declare them too.
Layers below the plugins (``tbsim.scenarios``) write plain tuples ``(name, type, default, help,
lo, hi, choices)``, which :func:`declared_options` turns into :class:`Option` values.

Types, as the readers (``tbsim.scenarios.options.OptionReader``) accept values: ``float`` (a
finite number; ``number`` also takes inf and nan, as Python's ``float()``), ``int`` (a whole
number; ``8.0``, as the TeamBots reader writes 8, counts), ``bool`` (true/false, yes/no, on/off,
1/0), ``choice`` (one of ``choices``, any case, ``-`` = ``_``), ``text`` (anything, or exactly one
of ``choices`` when given).
"""

from __future__ import annotations

import math
from collections.abc import Iterable
from dataclasses import dataclass
from typing import Any

__all__ = ["TYPES", "Option", "declared_options", "did_you_mean", "option_problem"]

#: The types an option may have (see the module docstring for what each accepts).
TYPES = ("float", "number", "int", "bool", "choice", "text")

_TRUE = {"true", "yes", "on", "1", "1.0"}
_FALSE = {"false", "no", "off", "0", "0.0"}


@dataclass(frozen=True)
class Option:
    """One option a class reads: its key, type, default (None: unset) and meaning."""

    name: str
    type: str
    default: Any = None
    help: str = ""
    lo: float | None = None
    hi: float | None = None
    choices: tuple[str, ...] = ()

    def __post_init__(self) -> None:
        if self.type not in TYPES:
            raise ValueError(f"option {self.name}: unknown type {self.type!r}; one of {', '.join(TYPES)}")
        object.__setattr__(self, "choices", tuple(self.choices))

    def type_text(self) -> str:
        """The type as the catalogue prints it: ``float in [0, 1]``, ``choice: a, b``."""
        text = self.type
        if self.lo is not None or self.hi is not None:
            lo = "-inf" if self.lo is None else _num(self.lo)
            hi = "inf" if self.hi is None else _num(self.hi)
            text += f" in [{lo}, {hi}]"
        if self.choices:
            text += ": " + ", ".join(self.choices)
        return text

    def default_text(self) -> str:
        if self.default is None:
            return "(unset)"
        if isinstance(self.default, bool):
            return "true" if self.default else "false"
        if isinstance(self.default, float):
            return f"{self.default:.10g}"
        return str(self.default)


def _num(x: float) -> str:
    return str(int(x)) if float(x).is_integer() else str(x)


def _as_option(item: Any) -> Option:
    if isinstance(item, Option):
        return item
    return Option(*item)


def declared_options(cls: Any) -> tuple[Option, ...] | None:
    """The options ``cls`` (a class, instance or lazy factory) declares; None if it declares none.

    A lazy factory (:class:`tbsim.plugins.lazy`) is resolved, importing its module.
    """
    resolve = getattr(cls, "resolve", None)
    if callable(resolve) and not isinstance(cls, type):
        cls = resolve()
    found = getattr(cls, "declared_options", None)
    if found is None:
        return None
    return tuple(_as_option(item) for item in found)


def option_problem(option: Option, value: str) -> str | None:
    """What is wrong with ``value`` for ``option`` ("expected a number"), or None if it is fine.

    Mirrors what the readers accept (an empty value means "unset", as they read it).
    """
    v = str(value).strip()
    if v == "":
        return None
    kind = option.type
    if kind in ("float", "number"):
        try:
            x = float(v)
        except ValueError:
            return "expected a number"
        if kind == "float" and not math.isfinite(x):
            return "expected a finite number"
        return _range_problem(option, x, "a number")
    if kind == "int":
        try:
            x = float(v)
        except ValueError:
            return "expected an integer"
        if not math.isfinite(x) or x != int(x):
            return "expected an integer"
        return _range_problem(option, int(x), "an integer")
    if kind == "bool":
        return None if v.lower() in _TRUE | _FALSE else "expected true or false"
    if kind == "choice":
        k = v.lower().replace("-", "_")
        if any(c.replace("-", "_") == k for c in option.choices):
            return None
        return "expected one of " + ", ".join(sorted(option.choices))
    if option.choices and v not in option.choices:
        return "expected one of " + ", ".join(option.choices)
    return None


def _range_problem(option: Option, x: float, what: str) -> str | None:
    lo, hi = option.lo, option.hi
    if (lo is not None and x < lo) or (hi is not None and x > hi):
        if option.type == "int" and hi is None:
            return f"expected an integer >= {_num(lo)}"  # type: ignore[arg-type]
        return f"expected {what} in [{'-inf' if lo is None else _num(lo)}, {'inf' if hi is None else _num(hi)}]"
    return None


def did_you_mean(key: str, known: Iterable[str]) -> list[str]:
    """The known keys closest to a misspelt one (at most three, closest first)."""
    import difflib  # only for a misspelt key: not paid at start-up

    pool = sorted(set(known))
    close = difflib.get_close_matches(key, pool, n=3, cutoff=0.6)
    low = key.lower()
    for name in pool:  # a case slip is always worth saying
        if name.lower() == low and name not in close:
            close.insert(0, name)
    return close[:3]

