"""``render_mode="rgb_array"``: frames drawn by tbsim's own renderer (the Pillow canvas).

The picture is what ``tbsim snapshot`` draws — field, robots, ball, score, the scene's ``view_*``
flags and the clock — as an ``(height, width, 3)`` uint8 array. Pillow is the optional
``images`` extra; asking for rgb_array without it is a :class:`tbsim.errors.TbsimError` at
construction, which names the extra to install.
"""

from __future__ import annotations

from typing import Any

import numpy as np

__all__ = ["RENDER_FPS", "RENDER_MODES", "check_render_mode", "render_frame"]

RENDER_MODES = ["rgb_array"]
#: SoccerBots' 50 ms step
RENDER_FPS = 20


def check_render_mode(render_mode: str | None) -> None:
    """Refuse unknown modes; make sure Pillow is there for rgb_array."""
    if render_mode is None:
        return
    if render_mode not in RENDER_MODES:
        raise ValueError(f"render_mode {render_mode!r} is not supported; use one of "
                         f"{RENDER_MODES} or None")
    from tbsim.render.raster import require_pillow

    require_pillow("render_mode='rgb_array'")


def render_frame(world: Any, scene: Any, sim_time: int | None, width: int) -> np.ndarray:
    """The world drawn as an RGB array ``width`` pixels wide."""
    from tbsim.render.raster import RasterCanvas
    from tbsim.render.scene import ViewFlags, draw_world

    settings = scene.settings
    canvas = RasterCanvas(tuple(settings.bounds), width)
    draw_world(world, canvas, ViewFlags.from_settings(settings), settings.background, sim_time)
    return np.asarray(canvas.to_image().convert("RGB"), dtype=np.uint8)
