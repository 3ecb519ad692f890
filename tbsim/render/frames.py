"""Write one SVG frame every K steps of a run (``tbsim run --frames DIR --every K``)."""

from __future__ import annotations

import os
from typing import Any

from tbsim.render.scene import ViewFlags, draw_world, record_trails
from tbsim.render.svg import SvgCanvas


def render_svg(kernel: Any, width: int = 800) -> SvgCanvas:
    world = kernel.world
    settings = kernel.scene.settings
    canvas = SvgCanvas(tuple(settings.bounds), width)
    draw_world(world, canvas, ViewFlags.from_settings(settings), settings.background, kernel.sim_time)
    return canvas


class FrameWriter:
    def __init__(self, kernel: Any, directory: str, every: int = 1) -> None:
        self.kernel = kernel
        self.directory = directory
        self.every = max(1, every)
        self.count = 0
        self.trails = bool(getattr(kernel.scene.settings, "view_robot_trails", False))

    def _frame(self, kernel: Any) -> None:
        if self.trails:
            record_trails(kernel.world)
        if kernel.steps % self.every == 0:
            name = f"frame-t{kernel.trial + 1:02d}-{kernel.steps:06d}.svg"
            render_svg(kernel).write(os.path.join(self.directory, name))
            self.count += 1

    def _first_frame(self, kernel: Any) -> None:
        render_svg(kernel).write(os.path.join(self.directory, f"frame-t{kernel.trial + 1:02d}-000000.svg"))
        self.count += 1

    def run(self) -> Any:
        return self.kernel.run(on_step=self._frame, on_trial_start=self._first_frame)
