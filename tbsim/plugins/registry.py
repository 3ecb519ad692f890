"""The name registry: .dsc class names → Python factories, with where each came from.

A .dsc names classes the way Java's class path would find them (fully qualified like
``EDU.gatech.cc.is.abstractrobot.SocSmallSim``, or bare like ``SchemaDemo``). Only names that a
plugin registered, or that a module on a directory the user passed with ``--path`` provides, can
be loaded: nothing in a data file can import arbitrary code.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable
from dataclasses import dataclass

from tbsim.errors import SourcePos, TbsimError

KINDS = ("object", "robot", "control")


@dataclass(frozen=True)
class Registration:
    kind: str
    name: str
    factory: Callable[[], object]
    origin: str
    alias_of: str | None = None


class Registry:
    """Names per kind. ``register`` is the callback handed to ``tbsim_register`` hooks."""

    def __init__(self) -> None:
        self._by_kind: dict[str, dict[str, Registration]] = {k: {} for k in KINDS}
        self._origin = "<api>"
        self.path_loader: Callable[[str, str], Callable[[], object] | None] | None = None

    def register(
        self, kind: str, name: str, factory: Callable[[], object], aliases: Iterable[str] = ()
    ) -> None:
        if kind not in KINDS:
            raise ValueError(f"unknown registration kind {kind!r}; one of {', '.join(KINDS)}")
        table = self._by_kind[kind]
        table[name] = Registration(kind, name, factory, self._origin)
        for alias in aliases:
            table[alias] = Registration(kind, alias, factory, self._origin, alias_of=name)

    __call__ = register

    def set_origin(self, origin: str) -> None:
        self._origin = origin

    def entries(self) -> list[Registration]:
        return [r for kind in KINDS for r in self._by_kind[kind].values()]

    def names(self, kind: str) -> list[str]:
        return list(self._by_kind[kind])

    def lookup(self, kind: str, name: str) -> Callable[[], object] | None:
        reg = self._by_kind[kind].get(name)
        if reg is not None:
            return reg.factory
        if self.path_loader is not None:
            factory = self.path_loader(kind, name)
            if factory is not None:
                self._by_kind[kind][name] = Registration(kind, name, factory, "--path")
                return factory
        return None

    def resolve(
        self,
        kind: str,
        name: str,
        pos: SourcePos | None = None,
        source_line: str | None = None,
    ) -> Callable[[], object]:
        """The factory for ``name``, or a TbsimError naming the closest registered names."""
        factory = self.lookup(kind, name)
        if factory is not None:
            return factory
        other = [k for k in KINDS if k != kind and name in self._by_kind[k]]
        what = {"object": "simulated object", "robot": "robot", "control": "control system"}[kind]
        conflict = getattr(self.path_loader, "conflicts", {}).get((kind, name))
        if conflict:
            msg = (f"class conflict for '{name}': the class found on a --path directory is"
                   f" {conflict}, not a {what}")
        elif other:
            msg = (
                f"class conflict for '{name}': it is a registered "
                f"{other[0] if other[0] != 'control' else 'control system'}, not a {what}"
            )
        else:
            import difflib  # only for an unknown name: not paid at start-up

            pool = self._by_kind[kind]
            bare = name.rsplit(".", 1)[-1]
            close = difflib.get_close_matches(name, pool, n=3, cutoff=0.5)
            close += [n for n in difflib.get_close_matches(bare, pool, n=3, cutoff=0.6)
                      if n not in close]
            hint = f"; did you mean {', '.join(repr(c) for c in close[:3])}?" if close else ""
            msg = (
                f"unable to find {what} class '{name}' (not registered by any plugin, and not "
                f"found on a --path directory){hint}"
            )
        raise TbsimError(msg, pos, source_line)
