"""A Pillow Canvas: PNG snapshots and the frames of GIF / MP4 recordings.

Pillow is an optional extra (``pip install 'tbsim[images]'``); importing this module without it
works, and making a canvas raises a :class:`TbsimError` that says which extra to install.

Two pixel modes:

* ``"RGB"`` for PNG and MP4, optionally drawn ``supersample`` times larger and scaled down for
  smooth edges;
* ``"P"`` (palette) for GIF: every ``0xRRGGBB`` colour gets a fixed palette index the first time it
  is used (:class:`Palette`), so frames need no colour quantisation and keep exact colours. Shapes
  and text are drawn without anti-aliasing, as Java's AWT did.

World coordinates (metres, +y North) map to pixels through the scene's ``bounds`` exactly as in
:class:`tbsim.render.svg.SvgCanvas`.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

from tbsim.errors import TbsimError

#: The optional extra that brings Pillow (see setup.cfg).
IMAGES_EXTRA = "images"
#: Palette index kept free for "unchanged pixel" in GIF delta frames.
TRANSPARENT_INDEX = 255


def require_pillow(what: str = "PNG and GIF output") -> Any:
    """Import Pillow or explain which extra to install."""
    try:
        import PIL.Image  # noqa: F401
        import PIL.ImageDraw  # noqa: F401
        import PIL.ImageFont  # noqa: F401
    except ImportError:
        raise TbsimError(
            f"{what} needs Pillow, which is not installed: pip install 'tbsim[{IMAGES_EXTRA}]' "
            "(or pip install pillow)"
        ) from None
    import PIL

    return PIL


class Palette:
    """A growing colour → index table for palette images (index 255 is reserved)."""

    def __init__(self) -> None:
        self.index: dict[int, int] = {}
        self.colours: list[int] = []

    def __len__(self) -> int:
        return len(self.colours)

    def lookup(self, colour: int) -> int:
        i = self.index.get(colour)
        if i is None:
            i = len(self.colours)
            if i >= TRANSPARENT_INDEX:  # full: use the nearest colour already there
                return min(self.index.items(), key=lambda kv: _distance(kv[0], colour))[1]
            self.index[colour] = i
            self.colours.append(colour)
        return i

    def to_bytes(self) -> bytes:
        """256 RGB triples (unused entries black), as a GIF colour table wants them."""
        out = bytearray(768)
        for i, c in enumerate(self.colours):
            out[3 * i:3 * i + 3] = bytes(((c >> 16) & 0xFF, (c >> 8) & 0xFF, c & 0xFF))
        return bytes(out)


def _distance(a: int, b: int) -> int:
    return sum((((a >> s) & 0xFF) - ((b >> s) & 0xFF)) ** 2 for s in (0, 8, 16))


def _rgb(c: int) -> tuple[int, int, int]:
    return ((c >> 16) & 0xFF, (c >> 8) & 0xFF, c & 0xFF)


_FONTS: dict[int, Any] = {}


def _font(size_px: int) -> Any:
    font = _FONTS.get(size_px)
    if font is None:
        from PIL import ImageFont

        try:
            font = ImageFont.load_default(size=size_px)
        except TypeError:  # Pillow < 10.1 has one bitmap size only
            font = ImageFont.load_default()
        _FONTS[size_px] = font
    return font


class RasterCanvas:
    """A Canvas that paints a Pillow image ``width`` pixels wide (height from the bounds' aspect)."""

    def __init__(self, bounds: tuple[float, float, float, float], width: int = 800, *,
                 mode: str = "RGB", supersample: int = 1, palette: Palette | None = None,
                 even: bool = False) -> None:
        require_pillow()
        from PIL import Image, ImageDraw

        if mode not in ("RGB", "P"):
            raise ValueError(f"mode must be RGB or P, not {mode!r}")
        left, right, bottom, top = bounds
        self.bounds = bounds
        self.width = int(width)
        self.scale = (right - left) / self.width  # metres per output pixel
        self.height = max(1, round((top - bottom) / self.scale))
        if even:  # video encoders want even sizes
            self.width += self.width % 2
            self.height += self.height % 2
        self.mode = mode
        self.ss = max(1, int(supersample)) if mode == "RGB" else 1
        self.palette = palette if palette is not None else (Palette() if mode == "P" else None)
        size = (self.width * self.ss, self.height * self.ss)
        if mode == "P":
            self.image = Image.new("P", size, 0)
        else:
            self.image = Image.new("RGB", size, (255, 255, 255))
        self.draw = ImageDraw.Draw(self.image)
        self.draw.fontmode = "1" if mode == "P" else "L"
        self._k = self.ss / self.scale  # world metres -> drawing pixels

    # -- coordinates and colours -----------------------------------------------------------
    def _px(self, x: float, y: float) -> tuple[float, float]:
        left, _, _, top = self.bounds
        k = self._k
        return (x - left) * k, (top - y) * k

    def _ink(self, c: int | None) -> Any:
        if c is None:
            return None
        c &= 0xFFFFFF
        if self.palette is not None:
            return self.palette.lookup(c)
        return _rgb(c)

    # -- the Canvas protocol ----------------------------------------------------------------
    def line(self, x1, y1, x2, y2, colour, width=1.0):  # type: ignore[no-untyped-def]
        w = max(1, round(width * self.ss))
        self.draw.line([self._px(x1, y1), self._px(x2, y2)], fill=self._ink(colour), width=w)

    def polyline(self, points: Sequence[tuple[float, float]], colour: int, width: float = 1.0) -> None:
        """Connected segments in one call (robot trails)."""
        pts = [self._px(x, y) for x, y in points]
        if len(pts) >= 2:
            self.draw.line(pts, fill=self._ink(colour), width=max(1, round(width * self.ss)))

    def circle(self, x, y, r, fill, outline=None):  # type: ignore[no-untyped-def]
        cx, cy = self._px(x, y)
        rp = r * self._k
        if rp < 0.5 and fill is None:
            return
        box = [cx - rp, cy - rp, cx + rp, cy + rp]
        self.draw.ellipse(box, fill=self._ink(fill), outline=self._ink(outline),
                          width=self.ss if outline is not None else 0)

    def polygon(self, points: Sequence[tuple[float, float]], fill,  # type: ignore[no-untyped-def]
                outline=None):
        pts = [self._px(x, y) for x, y in points]
        if len(pts) >= 2:
            self.draw.polygon(pts, fill=self._ink(fill), outline=self._ink(outline),
                              width=self.ss if outline is not None else 0)

    def rect(self, x1, y1, x2, y2, fill, outline=None):  # type: ignore[no-untyped-def]
        a, b = self._px(min(x1, x2), max(y1, y2))
        c, d = self._px(max(x1, x2), min(y1, y2))
        # Pillow's box includes its last pixel; shrink by one so a rectangle covers what SVG's does
        box = [round(a), round(b), max(round(a), round(c) - 1), max(round(b), round(d) - 1)]
        self.draw.rectangle(box, fill=self._ink(fill), outline=self._ink(outline),
                            width=self.ss if outline is not None else 0)

    def text(self, x, y, s, colour, size=10.0):  # type: ignore[no-untyped-def]
        if not s:
            return
        font = _font(max(6, round(size * self.ss)))
        try:
            self.draw.text(self._px(x, y), s, fill=self._ink(colour), font=font, anchor="ls")
        except (ValueError, TypeError):  # bitmap fonts do not support anchors
            px, py = self._px(x, y)
            self.draw.text((px, py - size * self.ss), s, fill=self._ink(colour), font=font)

    # -- output ------------------------------------------------------------------------------
    def to_image(self) -> Any:
        """The finished picture at the output size (P images carry their palette)."""
        im = self.image
        if self.ss > 1:  # a box average of each ss × ss block: smooth edges, and fast
            im = im.reduce(self.ss)
        if self.mode == "P":
            assert self.palette is not None
            im.putpalette(self.palette.to_bytes())
        return im

    def write_png(self, path: str) -> None:
        """Write the picture as a PNG, atomically (a file on disk is never half-written)."""
        import os
        import tempfile

        directory = os.path.dirname(os.path.abspath(path))
        fd, tmp = tempfile.mkstemp(prefix=".tbsim-", suffix=".png", dir=directory)
        os.close(fd)
        try:
            umask = os.umask(0)
            os.umask(umask)
            os.chmod(tmp, 0o666 & ~umask)  # mkstemp makes 0600; give the usual permissions
            self.to_image().save(tmp, format="PNG", optimize=True)
            os.replace(tmp, path)
        except BaseException:
            if os.path.exists(tmp):
                os.unlink(tmp)
            raise
