"""The Book domain's control systems, registered as a tbsim plugin (``Book.GainsDemo``,
``Book.GainsDemo2``, with the bare names as aliases)."""

from __future__ import annotations

from tbsim.plugins import hookimpl, lazy

BOOK_TEAMS = {
    "Book.GainsDemo": ("tbsim.controllers.book.gains:GainsDemo", ("GainsDemo",)),
    "Book.GainsDemo2": ("tbsim.controllers.book.gains:GainsDemo2", ("GainsDemo2",)),
}


@hookimpl
def tbsim_register(register):  # type: ignore[no-untyped-def]
    """Register the Book control systems as ``control`` factories."""
    for name, (target, aliases) in BOOK_TEAMS.items():
        register("control", name, lazy(target), aliases=aliases)
