"""``tbsim snapshot FILE.dsc out.svg [--step N]``: draw the scene, optionally after N steps."""

from __future__ import annotations

import argparse

from tbsim.commands._common import add_scene_options, make_kernel


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("snapshot", help="draw a scene (after N steps) to an SVG file")
    add_scene_options(p)
    p.add_argument("out", metavar="OUT.svg")
    p.add_argument("--step", type=int, default=0, metavar="N", help="steps to run first")
    p.add_argument("--width", type=int, default=800, help="image width in pixels")
    p.set_defaults(func=snapshot)


def snapshot(args: argparse.Namespace) -> int:
    from tbsim.render.frames import render_svg

    kernel = make_kernel(args)
    kernel.start_trial()
    if args.step > 0:
        kernel.run_trial(max_steps=args.step)
    render_svg(kernel, args.width).write(args.out)
    kernel.quit()
    return 0
