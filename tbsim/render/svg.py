"""A dependency-free SVG writer implementing the Canvas protocol.

World coordinates (metres, +y North) map to pixels through the scene's ``bounds``, keeping the
aspect ratio; ``write`` writes atomically so a frame on disk is never half-written.
"""

from __future__ import annotations

import os
import tempfile
from collections.abc import Sequence
from xml.sax.saxutils import escape


def _colour(c: int | None) -> str:
    return "none" if c is None else f"#{c & 0xFFFFFF:06x}"


class SvgCanvas:
    def __init__(self, bounds: tuple[float, float, float, float], width: int = 800) -> None:
        left, right, bottom, top = bounds
        self.bounds = bounds
        self.width = width
        self.scale = (right - left) / width  # metres per pixel
        self.height = max(1, round((top - bottom) / self.scale))
        self._parts: list[str] = []

    def _px(self, x: float, y: float) -> tuple[float, float]:
        left, _, _, top = self.bounds
        return (x - left) / self.scale, (top - y) / self.scale

    def line(self, x1, y1, x2, y2, colour, width=1.0):  # type: ignore[no-untyped-def]
        a, b = self._px(x1, y1)
        c, d = self._px(x2, y2)
        self._parts.append(
            f'<line x1="{a:.2f}" y1="{b:.2f}" x2="{c:.2f}" y2="{d:.2f}" '
            f'stroke="{_colour(colour)}" stroke-width="{width:g}"/>'
        )

    def circle(self, x, y, r, fill, outline=None):  # type: ignore[no-untyped-def]
        a, b = self._px(x, y)
        self._parts.append(
            f'<circle cx="{a:.2f}" cy="{b:.2f}" r="{r / self.scale:.2f}" fill="{_colour(fill)}" '
            f'stroke="{_colour(outline)}"/>'
        )

    def polygon(self, points: Sequence[tuple[float, float]], fill, outline=None):  # type: ignore[no-untyped-def]
        pts = " ".join("{:.2f},{:.2f}".format(*self._px(x, y)) for x, y in points)
        self._parts.append(
            f'<polygon points="{pts}" fill="{_colour(fill)}" stroke="{_colour(outline)}"/>'
        )

    def rect(self, x1, y1, x2, y2, fill, outline=None):  # type: ignore[no-untyped-def]
        a, b = self._px(min(x1, x2), max(y1, y2))
        c, d = self._px(max(x1, x2), min(y1, y2))
        self._parts.append(
            f'<rect x="{a:.2f}" y="{b:.2f}" width="{c - a:.2f}" height="{d - b:.2f}" '
            f'fill="{_colour(fill)}" stroke="{_colour(outline)}"/>'
        )

    def text(self, x, y, s, colour, size=10.0):  # type: ignore[no-untyped-def]
        a, b = self._px(x, y)
        self._parts.append(
            f'<text x="{a:.2f}" y="{b:.2f}" font-family="sans-serif" font-size="{size:g}" '
            f'fill="{_colour(colour)}">{escape(s)}</text>'
        )

    def to_string(self) -> str:
        head = (
            f'<svg xmlns="http://www.w3.org/2000/svg" width="{self.width}" height="{self.height}" '
            f'viewBox="0 0 {self.width} {self.height}">'
        )
        return "\n".join([head, *self._parts, "</svg>", ""])

    def write(self, path: str) -> None:
        directory = os.path.dirname(os.path.abspath(path))
        try:
            fd, tmp = tempfile.mkstemp(prefix=".tbsim-", suffix=".svg", dir=directory)
        except OSError as exc:  # report the file the user named, not the temporary one
            raise OSError(exc.errno, exc.strerror, path) from exc
        try:
            with os.fdopen(fd, "w", encoding="utf-8") as f:
                f.write(self.to_string())
            umask = os.umask(0)
            os.umask(umask)
            os.chmod(tmp, 0o666 & ~umask)  # mkstemp makes 0600; give the file normal permissions
            os.replace(tmp, path)
        except BaseException:
            if os.path.exists(tmp):
                os.unlink(tmp)
            raise
