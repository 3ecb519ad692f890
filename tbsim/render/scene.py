"""Draw a whole world onto a Canvas, in TeamBots' order (spec §3.7).

Background, then robot trails (``view_robot_trails``), then for each object in file order: a
robot's id and state string (``view_robot_ids`` / ``view_robot_state``), the object itself, and a
non-robot's state (``view_object_info``). The simulated clock goes in the bottom-left corner; the
soccer score is drawn by the ball itself, as in TeamBots.

Labels follow TeamBots' layout: a robot's number (``id % 5`` for soccer) just above its top-left,
its display string to the upper right, both in the robot's second colour; trails are the last
:data:`TRAIL_LENGTH` positions, also in the second colour.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from tbsim.geometry.shapes import wedge_points  # noqa: F401 - re-exported for drawing code
from tbsim.render.canvas import Canvas

#: Positions kept per robot trail (TeamBots' ``CircularBuffer(100)``).
TRAIL_LENGTH = 100
#: Label text size in pixels (Java's default dialog font is about this size).
LABEL_SIZE = 11.0


@dataclass
class ViewFlags:
    """The ``view_*`` directives: what is drawn besides the objects themselves."""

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
    """Draw ``world`` in TeamBots' order; ``sim_time`` (ms), when given, is shown as a clock."""
    left, right, bottom, top = canvas.bounds
    canvas.rect(left, bottom, right, top, background, None)
    if flags.robot_trails:
        for r in world.robots:
            draw_trail(canvas, r)
    ball = getattr(world, "ball", None)
    for obj in world.objects:
        if obj.is_robot:
            if flags.robot_ids:
                draw_robot_id(canvas, obj)
            if flags.robot_state:
                draw_robot_state(canvas, obj)
        obj.draw(canvas)
        # the ball already draws its state (the score line) as part of itself
        if flags.object_info and not obj.is_robot and obj is not ball:
            draw_object_info(canvas, obj)
    if sim_time is not None:
        draw_clock(canvas, sim_time, background)


def draw_trail(canvas: Canvas, robot: Any) -> None:
    """The robot's recent positions, joined, in its second colour.

    Canvases with a ``polyline(points, colour, width)`` method (Tk, raster) get one call; the
    protocol's ``line`` is used segment by segment otherwise.
    """
    trail = getattr(robot, "trail", ())
    if len(trail) < 2:
        return
    polyline = getattr(canvas, "polyline", None)
    if polyline is not None:
        polyline(list(trail), robot.bg, 1.0)
        return
    for (x1, y1), (x2, y2) in zip(trail, trail[1:]):
        canvas.line(x1, y1, x2, y2, robot.bg, 1.0)


def draw_robot_id(canvas: Canvas, robot: Any) -> None:
    """The robot's number above its top-left corner (soccer shows the player number id % 5)."""
    r = robot.radius
    canvas.text(robot.x - r, robot.y + r, str(getattr(robot, "num", robot.id)), robot.bg, LABEL_SIZE)


def draw_robot_state(canvas: Canvas, robot: Any) -> None:
    """The robot's display string, three pixels right of its top-right corner."""
    r = robot.radius
    canvas.text(robot.x + r + 3 * canvas.scale, robot.y + r, robot.state_text(), robot.bg, LABEL_SIZE)


def draw_object_info(canvas: Canvas, obj: Any) -> None:
    text = obj.state_text()
    if text:
        r = obj.radius
        canvas.text(obj.x + r + 3 * canvas.scale, obj.y + r, text, obj.bg, LABEL_SIZE)


def shown_time(kernel: Any) -> int:
    """The clock to show: the kernel time of the last step run (so a 600 s game ends at 600.00)."""
    if kernel.steps > 0 and kernel.world is not None:
        return int(kernel.world.sim_time)
    return int(kernel.sim_time)


def clock_text(sim_time: int) -> str:
    """``t = 123.45 s`` from a simulated time in ms."""
    return f"t = {sim_time / 1000.0:.2f} s"


def draw_clock(canvas: Canvas, sim_time: int, background: int = 0xFFFFFF) -> None:
    left, _, bottom, _ = canvas.bounds
    px = canvas.scale
    canvas.text(left + 6 * px, bottom + 6 * px, clock_text(sim_time), contrasting(background), 12.0)


def contrasting(colour: int) -> int:
    """Black or white, whichever reads better on ``colour``."""
    r, g, b = (colour >> 16) & 0xFF, (colour >> 8) & 0xFF, colour & 0xFF
    return 0x000000 if 0.299 * r + 0.587 * g + 0.114 * b > 140 else 0xFFFFFF


def record_trails(world: Any, length: int = TRAIL_LENGTH) -> None:
    """Append each robot's position to its trail (call once per step while trails may be shown)."""
    for r in world.robots:
        trail = getattr(r, "trail", None)
        if trail is None:
            continue
        p = (r.x, r.y)
        if trail and trail[-1] == p:
            continue  # TeamBots adds a point only when the robot moved
        trail.append(p)
        if len(trail) > length:
            del trail[0]

