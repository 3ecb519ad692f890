"""The Pillow canvas (PNG snapshots, GIF / MP4 frames) and `tbsim snapshot out.png`."""

from __future__ import annotations

from pathlib import Path

import pytest

PIL = pytest.importorskip("PIL")
from PIL import Image  # noqa: E402

from tbsim import dsc  # noqa: E402
from tbsim.cli import main  # noqa: E402
from tbsim.kernel import Kernel  # noqa: E402
from tbsim.render.raster import TRANSPARENT_INDEX, Palette, RasterCanvas  # noqa: E402
from tbsim.render.record import render_raster  # noqa: E402

BOUNDS = (-1.47, 1.47, -0.8625, 0.8625)
STOCK_DSC = Path(__file__).resolve().parents[2] / "descriptions" / "robocup.dsc"


def rgb(c: int) -> tuple[int, int, int]:
    return ((c >> 16) & 0xFF, (c >> 8) & 0xFF, c & 0xFF)


def test_size_follows_the_bounds_aspect():
    c = RasterCanvas(BOUNDS, 800)
    assert (c.width, c.height) == (800, 469)  # 800 × 1.725 / 2.94
    assert c.scale == pytest.approx(2.94 / 800)
    even = RasterCanvas(BOUNDS, 801, even=True)
    assert even.width % 2 == 0 and even.height % 2 == 0


@pytest.mark.parametrize("mode", ["RGB", "P"])
def test_shapes_land_where_the_world_coordinates_say(mode):
    c = RasterCanvas((0.0, 10.0, 0.0, 5.0), 100, mode=mode)  # 0.1 m per pixel, y up
    c.rect(0, 0, 10, 5, 0x009000, None)
    c.circle(2.0, 4.0, 0.5, 0xFF0000, None)  # near the top-left
    c.rect(7.0, 0.0, 10.0, 1.0, 0x0000FF, None)  # bottom-right corner
    c.line(5.0, 0.0, 5.0, 5.0, 0xFFFFFF, 1.0)
    im = c.to_image().convert("RGB")
    assert im.size == (100, 50)
    assert im.getpixel((20, 10)) == rgb(0xFF0000)  # (2, 4) m -> column 20, row 10
    assert im.getpixel((95, 47)) == rgb(0x0000FF)
    assert im.getpixel((50, 25)) == rgb(0xFFFFFF)
    assert im.getpixel((30, 30)) == rgb(0x009000)


def test_palette_mode_keeps_exact_colours_with_stable_indices():
    pal = Palette()
    assert [pal.lookup(c) for c in (0x009000, 0xFFFFFF, 0x009000, 0xEAEA00)] == [0, 1, 0, 2]
    assert len(pal.to_bytes()) == 768
    for i in range(300):
        pal.lookup(i * 1000)
    assert len(pal) == TRANSPARENT_INDEX  # index 255 stays free for GIF transparency


def test_stock_scene_kick_off_picture(tmp_path):
    k = Kernel(dsc.load(str(STOCK_DSC)))
    k.start_trial()
    im = render_raster(k, 800).to_image()
    assert im.size == (800, 469)
    px = 2.94 / 800

    def at(x, y):
        return im.getpixel((int((x + 1.47) / px), int((0.8625 - y) / px)))

    assert at(0.0, 0.0) == rgb(0xF0B000)  # the ball at the centre spot
    assert at(0.7, 0.3) == rgb(0x009000)  # open field: the background
    assert at(-1.44, 0.0) == rgb(0x0000FF)  # the West goal
    west_keeper = k.world.robots[0]
    # a quarter in the first colour straddles the heading: a point just beside the heading line
    assert at(west_keeper.x + 0.04, west_keeper.y + 0.01) == rgb(0xEAEA00)


def test_snapshot_writes_png_when_asked(tmp_path, small_scene):
    out = tmp_path / "kickoff.png"
    assert main(["snapshot", small_scene(), str(out), "--width", "400"]) == 0
    im = Image.open(out)
    assert im.format == "PNG" and im.size == (400, 235)
    svg = tmp_path / "kickoff.svg"
    assert main(["snapshot", small_scene(), str(svg)]) == 0
    assert svg.read_text().startswith("<svg")


def test_snapshot_png_without_pillow_names_the_extra(tmp_path, small_scene, monkeypatch, capsys):
    import sys

    for name in [m for m in sys.modules if m == "PIL" or m.startswith("PIL.")]:
        monkeypatch.setitem(sys.modules, name, None)
    monkeypatch.setitem(sys.modules, "PIL", None)
    assert main(["snapshot", small_scene(), str(tmp_path / "x.png")]) == 2
    err = capsys.readouterr().err
    assert "Pillow" in err and "tbsim[images]" in err
    assert not (tmp_path / "x.png").exists()
