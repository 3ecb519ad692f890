"""``tbsim run FILE.dsc``: run a scene headless and print the outcome.

The summary knows no domain: for each trial it prints the lines every domain's
``tbsim_report_lines`` hook makes of the trial's report (soccer: the goals and the score; forage:
what was picked up and delivered), then the trial's length, seed and math.
"""

from __future__ import annotations

import argparse
import os
import sys
from typing import Any

from tbsim.commands._common import add_json, add_quiet, add_scene_options, make_kernel
from tbsim.errors import TbsimError


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("run", help="run a scene headless and print the outcome",
                       description="Run a .dsc scene headless and print each trial's outcome "
                                   "(for soccer, each goal and the score).")
    add_scene_options(p)
    add_json(p)
    add_quiet(p)
    p.add_argument("--frames", metavar="DIR", help="write an SVG frame every --every steps into DIR")
    p.add_argument("--every", type=int, default=1, metavar="K",
                   help="frame interval in steps (for --frames and --record)")
    p.add_argument("--record", metavar="OUT.html|OUT.gif|OUT.mp4",
                   help="record the run as a self-contained HTML replay, an animated GIF (needs Pillow) "
                        "or an MP4 (needs imageio-ffmpeg)")
    p.add_argument("--fps", type=float, metavar="F",
                   help="frames per second of the recording (default: real time)")
    p.add_argument("--gui", action="store_true", help="watch the run in the viewer window")
    p.add_argument("--wall-limit", type=float, metavar="S",
                   help="stop the run (exit status 1) if it takes longer than S seconds of wall time")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from tbsim.commands._wall import check_wall_limit, wall_limit

    check_wall_limit(args.wall_limit)
    if args.wall_limit is not None and args.gui:
        raise TbsimError("--wall-limit applies to headless runs, not to --gui")
    with wall_limit(args.wall_limit):
        return _run(args)


def _run(args: argparse.Namespace) -> int:
    if args.every < 1:
        raise TbsimError(f"--every {args.every}: the frame interval must be at least 1 step")
    if sum(bool(x) for x in (args.frames, args.record, args.gui)) > 1:
        raise TbsimError("choose one of --frames, --record and --gui")
    if args.fps is not None and not args.record:
        raise TbsimError("--fps applies to --record only")
    if args.gui:
        from tbsim.commands.view import watch

        result = watch(args, autostart=True)
        if result is None:  # the window was closed before the run ended
            return 0
        hooks = None
    elif args.record and args.record.lower().endswith(".html"):
        from tbsim.render.replay import ReplayRecorder

        if args.fps is not None:
            raise TbsimError("--fps applies to GIF and MP4 recordings; an HTML replay has its own speed control")
        kernel = make_kernel(args)
        result = ReplayRecorder(kernel, args.record, every=args.every).run()
        hooks = kernel.pm.hook
    elif args.record:
        from tbsim.render.record import Recorder

        kernel = make_kernel(args)
        result = Recorder(kernel, args.record, fps=args.fps, every=args.every).run()
        hooks = kernel.pm.hook
    else:
        kernel = make_kernel(args)
        if getattr(args, "owns_process", False):
            _freeze_startup()
        result = _run_headless(args, kernel)
        hooks = kernel.pm.hook
    if args.json:
        sys.stdout.write(result.to_json() + "\n")
    elif not args.quiet:
        for line in summary_lines(result, hooks):
            print(line)
    return 0


def _freeze_startup() -> None:
    """Move everything built so far (modules, classes, the world) out of the cycle collector's
    generations: it lives until the process ends, and the collector's passes over it during the
    game and its full pass at exit cost an idle game ~15 % of its CPU. Only in a process tbsim
    owns (never for a Python caller of :func:`tbsim.cli.main`); what the run creates afterwards is
    collected as before, and no result depends on it."""
    import gc

    gc.freeze()


def _run_headless(args: argparse.Namespace, kernel: Any) -> Any:
    if args.frames:
        from tbsim.render.frames import FrameWriter

        os.makedirs(args.frames, exist_ok=True)
        return FrameWriter(kernel, args.frames, args.every).run()
    return kernel.run()


def summary_lines(result: Any, hooks: Any = None) -> list[str]:
    """Per trial, every domain's lines for its report, then ``trial N: ... steps ...``.

    ``hooks`` is a plugin manager's hook relay (default: the built-in and installed plugins').
    """
    if hooks is None:
        from tbsim.plugins import make_plugin_manager

        hooks = make_plugin_manager().hook
    lines: list[str] = []
    for trial in result.trials:
        # pluggy calls the last registered plugin first: reversed, built-in domains come first
        for domain_lines in reversed(hooks.tbsim_report_lines(report=trial.report)):
            lines.extend(domain_lines)
        lines.append(f"trial {trial.trial + 1}: {trial.steps} steps, {trial.sim_time_ms} ms "
                     f"simulated (seed {result.seed}, {result.math} math{_impl(result.math)})")
    return lines


def _impl(math: str) -> str:
    """Which build ran: compiled extensions or the pure-Python twins (same results, other speed)."""
    from tbsim import build

    return f", {build()}"
