"""Argument values as TeamBots reads them: colours and on/off flags (spec §2.6)."""

from __future__ import annotations

import re

_HEX = re.compile(r"[0-9A-Fa-f]+")
INT_MAX = 0x7FFFFFFF


def hex_colour(word: str) -> int | None:
    """A colour word: every x/X becomes 0, then a signed 32-bit hex int; None if Java rejects it.

    ``x009000``, ``X00000`` (fewer digits) and ``FF0000`` all work; ``red`` or anything above
    0x7FFFFFFF makes ``Integer.parseInt`` throw. The colour is the low 24 bits.
    """
    digits = word.replace("x", "0").replace("X", "0")
    if not _HEX.fullmatch(digits):
        return None
    value = int(digits, 16)
    if value > INT_MAX:
        return None
    return value & 0xFFFFFF


def decimal_colour(value_as_int: int) -> int:
    """A colour given as a number: its (int) value, low 24 bits (``36864`` is 0x009000)."""
    return value_as_int & 0xFFFFFF


def flag_is(text: str, word: str) -> bool:
    """TeamBots compares a flag's text case-insensitively with ``on`` (``off`` for graphics)."""
    return text.lower() == word
