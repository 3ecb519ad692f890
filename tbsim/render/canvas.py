"""The Canvas protocol: what ``draw(canvas)`` methods draw on.

The engine never imports a GUI. Objects draw themselves in **world coordinates** (metres, +y
North) onto anything that implements this small protocol: the SVG writer, the Tk viewer, an image
recorder, or a recording canvas in tests. Colours are ``0xRRGGBB`` ints; ``None`` means "none".
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Protocol


class Canvas(Protocol):
    #: world rectangle being shown: (left, right, bottom, top), from the .dsc ``bounds``.
    bounds: tuple[float, float, float, float]
    #: metres per pixel (objects use it to size text and hairlines the way TeamBots did).
    scale: float

    def line(self, x1: float, y1: float, x2: float, y2: float, colour: int, width: float = 1.0) -> None:
        """A straight line; ``width`` in pixels."""

    def circle(self, x: float, y: float, r: float, fill: int | None, outline: int | None = None) -> None:
        """A circle of radius ``r`` metres."""

    def polygon(self, points: Sequence[tuple[float, float]], fill: int | None, outline: int | None = None) -> None:
        """A closed polygon."""

    def rect(self, x1: float, y1: float, x2: float, y2: float, fill: int | None, outline: int | None = None) -> None:
        """An axis-aligned rectangle between two corners."""

    def text(self, x: float, y: float, s: str, colour: int, size: float = 10.0) -> None:
        """Text whose baseline starts at (x, y); ``size`` in pixels."""


class RecordingCanvas:
    """A Canvas that records every call as a tuple; for tests and for replaying a frame."""

    def __init__(self, bounds: tuple[float, float, float, float] = (-5.0, 5.0, -5.0, 5.0), scale: float = 0.01) -> None:
        self.bounds = bounds
        self.scale = scale
        self.calls: list[tuple] = []

    def line(self, x1, y1, x2, y2, colour, width=1.0):  # type: ignore[no-untyped-def]
        self.calls.append(("line", x1, y1, x2, y2, colour, width))

    def circle(self, x, y, r, fill, outline=None):  # type: ignore[no-untyped-def]
        self.calls.append(("circle", x, y, r, fill, outline))

    def polygon(self, points, fill, outline=None):  # type: ignore[no-untyped-def]
        self.calls.append(("polygon", tuple(points), fill, outline))

    def rect(self, x1, y1, x2, y2, fill, outline=None):  # type: ignore[no-untyped-def]
        self.calls.append(("rect", x1, y1, x2, y2, fill, outline))

    def text(self, x, y, s, colour, size=10.0):  # type: ignore[no-untyped-def]
        self.calls.append(("text", x, y, s, colour, size))
