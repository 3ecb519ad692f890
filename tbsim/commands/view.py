"""``tbsim view FILE.dsc``: watch a scene in a window (TeamBots' TBSim GUI).

Like TeamBots, the window opens paused (``--start`` starts at once). Start / pause, single step,
restart, the speed (real time × a factor, or as fast as possible), the ``view_*`` toggles and
File → Open are in the window; the status line shows the clock and the score. ``tbsim run FILE
--gui`` opens the same window, already running.
"""

from __future__ import annotations

import argparse
import copy
import os
from typing import Any

from tbsim.commands._common import add_scene_options, load_scene, make_kernel
from tbsim.errors import TbsimError


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("view", help="watch a scene in a window (start, pause, step, speed, views)",
                       description="Open a window that plays the scene. Keys: Space start/pause, "
                                   "S step, R restart, I/T/D/O toggle ids/trails/state/info, "
                                   "Ctrl+O open, Ctrl+Q quit.")
    add_scene_options(p)
    p.add_argument("--speed", default="1", metavar="X|max",
                   help="real time × X (default 1), or max for as fast as possible")
    p.add_argument("--start", action="store_true", help="start playing at once (TeamBots opens paused)")
    p.add_argument("--size", metavar="WxH", help="canvas size in pixels (default: the scene's windowsize)")
    p.set_defaults(func=view)


def _parse_size(text: str | None) -> tuple[int, int] | None:
    if not text:
        return None
    try:
        w, h = (int(v) for v in text.lower().split("x"))
    except ValueError:
        raise TbsimError(f"--size {text!r}: expected WIDTHxHEIGHT, e.g. 800x470") from None
    if w < 50 or h < 50:
        raise TbsimError(f"--size {text!r}: at least 50x50 pixels")
    return w, h


def kernel_factory(args: argparse.Namespace, path: str | None = None) -> Any:
    """A no-argument function building a fresh kernel for ``path`` with the command's options.

    The file is parsed at once (a bad file is reported before anything changes) and read again
    on every later call, so Restart picks up edits to the .dsc.
    """
    a = copy.copy(args)
    if path is not None:
        a.file = path
    parsed = [load_scene(a)]

    def make() -> Any:
        scene = parsed.pop() if parsed else load_scene(a)
        return make_kernel(a, scene)

    return make


def watch(args: argparse.Namespace, autostart: bool = False) -> Any:
    """Open the viewer; returns the RunResult if the run was played to its end, else None."""
    from tbsim.render.playback import Playback, parse_speed
    from tbsim.render.tk import Viewer, open_root

    try:
        speed = parse_speed(getattr(args, "speed", "1") or "1")
    except ValueError:
        raise TbsimError(f"--speed {args.speed!r}: expected a positive factor or max") from None
    size = _parse_size(getattr(args, "size", None))
    make = kernel_factory(args)  # a bad file is reported before a window opens
    root = open_root()
    try:
        playback = Playback(make, speed=speed)
    except BaseException:
        root.destroy()
        raise
    viewer = Viewer(playback, root=root, title=f"{os.path.basename(args.file)} — tbsim", size=size,
                    open_scene=lambda path: kernel_factory(args, path))
    if autostart or getattr(args, "start", False):
        viewer.start()
    try:
        viewer.run()
    finally:
        playback.close()
    return playback.kernel.result if playback.finished and playback.kernel is not None else None


def view(args: argparse.Namespace) -> int:
    watch(args)
    return 0
