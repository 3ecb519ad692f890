"""Headless recordings: ``tbsim run FILE.dsc --record out.gif|out.mp4 [--fps F] [--every K]``.

Frames are drawn with :func:`tbsim.render.scene.draw_world` onto a :class:`RasterCanvas` and
**streamed** to the writer one at a time, so a full 12,001-step game records in bounded memory:

* GIF: our own small GIF89a container around Pillow's LZW frame encoder. Each frame after the
  first stores only the rectangle that changed, with unchanged pixels transparent, and the palette
  maps scene colours exactly (no quantisation). Only the previous frame is kept.
* MP4: imageio's ffmpeg writer (H.264), fed frame by frame through a pipe.

Which frames: the start of each trial (step 0), every ``every``-th step, and the trial's last step
(so the final score is always shown). A trial of ``n`` steps gives ``1 + ceil(n / every)`` frames.
The default rate is real time: ``1000 / (timestep × every)`` frames per second.
"""

from __future__ import annotations

import os
import sys
from typing import Any

from tbsim.errors import TbsimError
from tbsim.render.raster import TRANSPARENT_INDEX, Palette, RasterCanvas, require_pillow
from tbsim.render.scene import ViewFlags, draw_world, record_trails, shown_time

#: The optional extra that brings imageio and its ffmpeg binary (see setup.cfg).
VIDEO_EXTRA = "video"
#: Browsers show GIF delays under 20 ms as 100 ms; faster GIFs are slowed to this.
GIF_MAX_FPS = 50.0


def render_raster(kernel: Any, width: int = 800, **canvas_options: Any) -> RasterCanvas:
    """Draw the kernel's current world onto a new RasterCanvas (as the viewer would show it)."""
    settings = kernel.scene.settings
    canvas = RasterCanvas(tuple(settings.bounds), width, **canvas_options)
    draw_world(kernel.world, canvas, ViewFlags.from_settings(settings), settings.background,
               shown_time(kernel))
    return canvas


def frame_count(steps: int, every: int) -> int:
    """Frames recorded for a trial of ``steps`` steps: step 0, every K-th step and the last one."""
    every = max(1, every)
    return 1 + -(-steps // every)


# -- writers -----------------------------------------------------------------------------------
class GifStream:
    """Write an animated GIF frame by frame, keeping only the previous frame in memory."""

    def __init__(self, path: str, fps: float, loop: int = 0) -> None:
        require_pillow("GIF recording")
        self.path = path
        self.fps = float(fps)
        self.loop = loop
        self.frames = 0
        self._f = open(path, "wb")
        self._prev: Any = None
        self._palette_len = 0
        self._t_cs = 0.0  # exact running time in centiseconds, so rounding never drifts

    def _duration_ms(self) -> int:
        start = round(self._t_cs)
        self._t_cs += 100.0 / self.fps
        return 10 * max(2, round(self._t_cs) - start)

    def _header(self, size: tuple[int, int], palette: Palette) -> None:
        w, h = size
        out = bytearray(b"GIF89a")
        out += w.to_bytes(2, "little") + h.to_bytes(2, "little")
        out += bytes((0xF7, 0, 0))  # global colour table of 256 entries, background 0
        out += palette.to_bytes()
        if self.loop is not None:  # NETSCAPE2.0 looping extension
            out += b"!\xff\x0bNETSCAPE2.0\x03\x01" + self.loop.to_bytes(2, "little") + b"\x00"
        self._f.write(out)
        self._palette_len = len(palette)

    def add(self, canvas: RasterCanvas) -> None:
        """Append the picture on ``canvas`` (a ``mode="P"`` RasterCanvas sharing one Palette)."""
        from PIL import GifImagePlugin, Image, ImageChops

        assert canvas.mode == "P" and canvas.palette is not None
        palette = canvas.palette
        im = canvas.to_image()
        duration = self._duration_ms()
        params: dict[str, Any] = {"duration": duration, "disposal": 1}
        if self._prev is None:
            self._header(im.size, palette)
            frame, offset = im, (0, 0)
        else:
            cur_l = Image.frombytes("L", im.size, im.tobytes())
            delta = ImageChops.difference(self._prev, cur_l)
            bbox = delta.getbbox()
            if bbox is None:  # nothing changed: a one-pixel transparent frame holds the time
                bbox = (0, 0, 1, 1)
            frame = im.crop(bbox)
            unchanged = delta.crop(bbox).point([255] + [0] * 255, "1")
            frame.paste(TRANSPARENT_INDEX, mask=unchanged)
            offset = bbox[:2]
            params["transparency"] = TRANSPARENT_INDEX
            if len(palette) != self._palette_len:  # colours added since the header
                frame.putpalette(palette.to_bytes())
                params["include_color_table"] = True
        self._prev = Image.frombytes("L", im.size, im.tobytes())
        for chunk in GifImagePlugin.getdata(frame, offset, **params):
            self._f.write(chunk)
        self.frames += 1

    def close(self) -> None:
        if not self._f.closed:
            self._f.write(b";")
            self._f.close()


class Mp4Stream:
    """Write an H.264 MP4 through imageio's ffmpeg writer, one frame at a time."""

    def __init__(self, path: str, fps: float) -> None:
        require_pillow("MP4 recording")
        try:
            import imageio.v2 as imageio
            import imageio_ffmpeg  # noqa: F401
        except ImportError:
            raise TbsimError(
                f"MP4 recording needs imageio with ffmpeg, which is not installed: "
                f"pip install 'tbsim[{VIDEO_EXTRA}]' (or pip install imageio imageio-ffmpeg)"
            ) from None
        self.path = path
        self.frames = 0
        self._writer = imageio.get_writer(path, format="FFMPEG", mode="I", fps=fps,
                                          codec="libx264", pixelformat="yuv420p",
                                          macro_block_size=1, ffmpeg_log_level="error")

    def add(self, canvas: RasterCanvas) -> None:
        import numpy as np

        self._writer.append_data(np.asarray(canvas.to_image().convert("RGB")))
        self.frames += 1

    def close(self) -> None:
        self._writer.close()


# -- the recorder ------------------------------------------------------------------------------
class Recorder:
    """Run every trial of a kernel headless and record it to ``path`` (.gif or .mp4)."""

    def __init__(self, kernel: Any, path: str, *, fps: float | None = None, every: int = 1,
                 width: int = 640) -> None:
        self.kernel = kernel
        self.path = path
        self.every = max(1, int(every))
        self.width = int(width)
        ext = os.path.splitext(path)[1].lower()
        if ext not in (".gif", ".mp4"):
            raise TbsimError(f"--record {path}: the file name must end in .html, .gif or .mp4")
        self.kind = ext[1:]
        if fps is None:
            fps = 1000.0 / (kernel.timestep * self.every)  # real time
            if self.kind == "gif":
                fps = min(fps, GIF_MAX_FPS)
        elif fps <= 0:
            raise TbsimError(f"--fps {fps:g}: the frame rate must be positive")
        elif self.kind == "gif" and fps > GIF_MAX_FPS:
            print(f"tbsim: GIF frame rate {fps:g} is above {GIF_MAX_FPS:g}, which viewers cannot "
                  f"show; using {GIF_MAX_FPS:g}", file=sys.stderr)
            fps = GIF_MAX_FPS
        self.fps = float(fps)
        self.trails = bool(getattr(kernel.scene.settings, "view_robot_trails", False))
        self.frames = 0
        self._stream: Any = None
        self._palette = Palette()

    def _open(self) -> Any:
        directory = os.path.dirname(os.path.abspath(self.path))
        if not os.path.isdir(directory):
            raise TbsimError(f"--record {self.path}: directory {directory} does not exist")
        if self.kind == "gif":
            return GifStream(self.path, self.fps)
        return Mp4Stream(self.path, self.fps)

    def _frame(self) -> None:
        if self.kind == "gif":
            canvas = render_raster(self.kernel, self.width, mode="P", palette=self._palette)
        else:
            canvas = render_raster(self.kernel, self.width, mode="RGB", supersample=2, even=True)
        self._stream.add(canvas)
        self.frames += 1

    def _trial_start(self, kernel: Any) -> None:
        self._last_recorded = 0
        self._frame()

    def _trial_done(self, kernel: Any) -> None:
        if self._last_recorded != kernel.steps:  # the last step is always recorded
            self._frame()

    def _on_step(self, kernel: Any) -> None:
        if self.trails:
            record_trails(kernel.world)
        if kernel.steps % self.every == 0:
            self._frame()
            self._last_recorded = kernel.steps

    def run(self) -> Any:
        """Play all trials, recording as they go; returns the kernel's RunResult."""
        k = self.kernel
        if k.timeout <= 0:
            return k.run()  # raises the kernel's "no timeout" error before anything is written
        self._stream = self._open()
        ok = False
        try:
            k.run(on_step=self._on_step, on_trial_start=self._trial_start,
                  on_trial_done=self._trial_done)
            ok = True
        finally:
            self._stream.close()  # a stopped recording is still a valid file
            if not ok and self.frames:
                print(f"tbsim: recording stopped at step {k.steps} of trial {k.trial + 1}; "
                      f"{self.path} holds the {self.frames} frames so far", file=sys.stderr)
        return k.result

