"""``tbsim run FILE.dsc``: run a scene headless and print the outcome."""

from __future__ import annotations

import argparse
import json
import os
import sys

from tbsim.commands._common import add_scene_options, make_kernel


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("run", help="run a scene headless and print the outcome",
                       description="Run a .dsc scene headless; for soccer, print the score and goals.")
    add_scene_options(p)
    p.add_argument("--json", action="store_true", help="print exactly one JSON object")
    p.add_argument("--quiet", action="store_true", help="print nothing but errors")
    p.add_argument("--frames", metavar="DIR", help="write an SVG frame every --every steps into DIR")
    p.add_argument("--every", type=int, default=1, metavar="K", help="frame interval in steps")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    kernel = make_kernel(args)
    if args.frames:
        from tbsim.render.frames import FrameWriter

        os.makedirs(args.frames, exist_ok=True)
        writer = FrameWriter(kernel, args.frames, args.every)
        result = writer.run()
    else:
        result = kernel.run()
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
                    f"{result.math} math)"
                )
            else:
                print(f"trial {trial.trial + 1}: {trial.steps} steps, {trial.sim_time_ms} ms simulated")
    return 0
