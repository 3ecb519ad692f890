"""``tbsim snapshot FILE.dsc out.svg|out.png [--step N]``: draw the scene, optionally after N steps.

The output's suffix picks the format: ``.png`` is drawn with Pillow (the ``images`` extra),
anything else is SVG.
"""

from __future__ import annotations

import argparse

from tbsim.commands._common import add_scene_options, make_kernel


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("snapshot", help="draw a scene (after N steps) to an SVG or PNG file")
    add_scene_options(p)
    p.add_argument("out", metavar="OUT.svg|OUT.png")
    p.add_argument("--step", type=int, default=0, metavar="N", help="steps to run first")
    p.add_argument("--width", type=int, default=800, help="image width in pixels")
    p.set_defaults(func=snapshot)


def snapshot(args: argparse.Namespace) -> int:
    from tbsim.render.frames import render_svg

    png = args.out.lower().endswith(".png")
    if png:
        from tbsim.render.raster import require_pillow

        require_pillow("PNG snapshots")  # before the run, not after it
    kernel = make_kernel(args)
    kernel.start_trial()
    if args.step > 0:
        if getattr(kernel.scene.settings, "view_robot_trails", False):
            from tbsim.render.scene import record_trails

            kernel.run_trial(max_steps=args.step, on_step=lambda k: record_trails(k.world))
        else:
            kernel.run_trial(max_steps=args.step)
    if png:
        from tbsim.render.record import render_raster

        render_raster(kernel, args.width, supersample=2).write_png(args.out)
    else:
        render_svg(kernel, args.width).write(args.out)
    kernel.quit()
    return 0
