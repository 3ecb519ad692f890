"""The Book domain's control systems, registered as a tbsim plugin (``Book.GainsDemo``,
``Book.GainsDemo2``, with the bare names as aliases)."""

from __future__ import annotations

from tbsim.controllers.book.gains import GainsDemo, GainsDemo2
from tbsim.plugins import hookimpl

BOOK_TEAMS = {
    "Book.GainsDemo": (GainsDemo, ("GainsDemo",)),
    "Book.GainsDemo2": (GainsDemo2, ("GainsDemo2",)),
}


@hookimpl
def tbsim_register(register):  # type: ignore[no-untyped-def]
    """Register the Book control systems as ``control`` factories."""
    for name, (cls, aliases) in BOOK_TEAMS.items():
        register("control", name, cls, aliases=aliases)
