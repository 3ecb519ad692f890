"""``tbsim run FILE.dsc``: run a scene headless and print the outcome."""

from __future__ import annotations

import argparse
import json
import os
import sys

from tbsim.commands._common import add_scene_options, make_kernel
from tbsim.errors import TbsimError


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("run", help="run a scene headless and print the outcome",
                       description="Run a .dsc scene headless; for soccer, print the score and goals.")
    add_scene_options(p)
    p.add_argument("--json", action="store_true", help="print exactly one JSON object")
    p.add_argument("--quiet", action="store_true", help="print nothing but errors")
    p.add_argument("--frames", metavar="DIR", help="write an SVG frame every --every steps into DIR")
    p.add_argument("--every", type=int, default=1, metavar="K",
                   help="frame interval in steps (for --frames and --record)")
    p.add_argument("--record", metavar="OUT.html|OUT.gif|OUT.mp4",
                   help="record the run as a self-contained HTML replay, an animated GIF (needs Pillow) "
                        "or an MP4 (needs imageio-ffmpeg)")
    p.add_argument("--fps", type=float, metavar="F",
                   help="frames per second of the recording (default: real time)")
    p.add_argument("--gui", action="store_true", help="watch the run in the viewer window")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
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
    elif args.record and args.record.lower().endswith(".html"):
        from tbsim.render.replay import ReplayRecorder

        if args.fps is not None:
            raise TbsimError("--fps applies to GIF and MP4 recordings; an HTML replay has its own speed control")
        result = ReplayRecorder(make_kernel(args), args.record, every=args.every).run()
    elif args.record:
        from tbsim.render.record import Recorder

        kernel = make_kernel(args)
        result = Recorder(kernel, args.record, fps=args.fps, every=args.every).run()
    else:
        result = _run_headless(args)
    _print_result(args, result)
    return 0


def _run_headless(args: argparse.Namespace):  # type: ignore[no-untyped-def]
    kernel = make_kernel(args)
    if args.frames:
        from tbsim.render.frames import FrameWriter

        os.makedirs(args.frames, exist_ok=True)
        writer = FrameWriter(kernel, args.frames, args.every)
        result = writer.run()
    else:
        result = kernel.run()
    return result


def _print_result(args: argparse.Namespace, result) -> None:  # type: ignore[no-untyped-def]
    if args.json:
        json.dump(result.to_json_dict(), sys.stdout)
        sys.stdout.write("\n")
    elif not args.quiet:
        for trial in result.trials:
            rep = trial.report
            for sim_ms, w, e in rep.get("goals", ()):
                print(f"{w} {e}")
            if "west" in rep:
                print(
                    f"trial {trial.trial + 1}: West {rep['west']} - {rep['east']} East "
                    f"({trial.steps} steps, {trial.sim_time_ms} ms simulated, seed {result.seed}, "
                    f"{result.math} math{_impl(result.math)})"
                )
            else:
                print(f"trial {trial.trial + 1}: {trial.steps} steps, {trial.sim_time_ms} ms simulated")
            if "scenario" in rep:
                outcomes = ", ".join(f"{n} {o}" for o, n in sorted((rep.get("outcomes") or {}).items()))
                mean = rep.get("mean_return")
                print(f"  {rep['scenario']}: {rep.get('episodes', 0)} episodes ({outcomes or 'none ended'})"
                      + (f", mean return {mean:.3f}" if mean is not None else ""))
            forage = rep.get("forage")
            if forage:
                def counts(kind: str) -> str:
                    items = forage.get(kind) or {}
                    total = sum(items.values())
                    detail = ", ".join(f"{n} {c}" for c, n in sorted(items.items()))
                    return f"{total}" + (f" ({detail})" if detail else "")

                print(f"  picked up {counts('picked_up')}; delivered {counts('delivered')}; "
                      f"remaining {counts('remaining')}")


def _impl(math: str) -> str:
    if math != "exact":
        return ""
    from tbsim import jmath

    return ", compiled fdlibm" if jmath.implementation() == "compiled" else ", pure-Python fdlibm"
