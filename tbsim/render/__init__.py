"""Rendering: the Canvas protocol, whole-world drawing and writers (SVG; Tk and GIF optional)."""

from tbsim.render.canvas import Canvas, RecordingCanvas
from tbsim.render.scene import ViewFlags, draw_world
from tbsim.render.svg import SvgCanvas

__all__ = ["Canvas", "RecordingCanvas", "SvgCanvas", "ViewFlags", "draw_world"]
