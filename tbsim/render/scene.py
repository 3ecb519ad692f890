"""Draw a whole world onto a Canvas, in TeamBots' order (spec §3.7).

Background, then robot trails (``view_robot_trails``), then for each object in file order its id
and state (robots, ``view_robot_ids`` / ``view_robot_state``), the object itself, and non-robot
state (``view_object_info``). The clock and score go in the top-left corner.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from tbsim.render.canvas import Canvas


@dataclass
class ViewFlags:
    robot_trails: bool = False
    robot_ids: bool = False
    robot_state: bool = False
    object_info: bool = False

    @classmethod
    def from_settings(cls, settings: Any) -> "ViewFlags":
        return cls(
            robot_trails=bool(getattr(settings, "view_robot_trails", False)),
            robot_ids=bool(getattr(settings, "view_robot_ids", False)),
            robot_state=bool(getattr(settings, "view_robot_state", False)),
            object_info=bool(getattr(settings, "view_object_info", False)),
        )


def draw_world(world: Any, canvas: Canvas, flags: ViewFlags, background: int = 0xFFFFFF,
               sim_time: int | None = None) -> None:
    left, right, bottom, top = canvas.bounds
    canvas.rect(left, bottom, right, top, background, None)
    px = canvas.scale
    if flags.robot_trails:
        for r in world.robots:
            trail = getattr(r, "trail", ())
            for (x1, y1), (x2, y2) in zip(trail, trail[1:]):
                canvas.line(x1, y1, x2, y2, r.fg, 1.0)
    for obj in world.objects:
        obj.draw(canvas)
        if obj.is_robot:
            if flags.robot_ids:
                canvas.text(obj.x + 0.07, obj.y + 0.07, str(obj.id), 0x000000, 10.0)
            if flags.robot_state:
                canvas.text(obj.x + 0.07, obj.y - 0.07 - 10 * px, obj.state_text(), 0x000000, 10.0)
        elif flags.object_info:
            text = obj.state_text()
            if text:
                canvas.text(obj.x + 0.03, obj.y + 0.03, text, 0x000000, 10.0)
    ball = getattr(world, "ball", None)
    label = []
    if sim_time is not None:
        label.append(f"t = {sim_time / 1000.0:.2f} s")
    if ball is not None and hasattr(ball, "state_text"):
        label.append(ball.state_text())
    if label:
        canvas.text(left + 12 * px, top - 16 * px, "   ".join(label), 0x000000, 12.0)


def record_trails(world: Any, length: int = 200) -> None:
    """Append each robot's position to its trail (called per step when trails are shown)."""
    for r in world.robots:
        trail = getattr(r, "trail", None)
        if trail is not None:
            trail.append((r.x, r.y))
            if len(trail) > length:
                del trail[0]
