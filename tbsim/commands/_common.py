"""Options shared by the commands that load and run a scene (run, snapshot, batch, view)."""

from __future__ import annotations

import argparse
import sys
from typing import Any

from tbsim.errors import TbsimError


def add_scene_options(p: argparse.ArgumentParser) -> None:
    p.add_argument("file", metavar="FILE.dsc", help="the description file")
    p.add_argument("--seed", type=int, help="override the scene's seed")
    p.add_argument("--timeout", type=int, metavar="MS", help="override the scene's timeout (ms)")
    p.add_argument("--trials", type=int, help="override the scene's number of trials")
    p.add_argument(
        "--path", action="append", default=[], metavar="DIR",
        help="directory whose modules may provide control systems (repeatable; like Java's classpath)",
    )
    p.add_argument(
        "--set", action="append", default=[], metavar="KEY=VALUE",
        help="an option every control system sees, after the scene's dictionary (repeatable)",
    )
    mode = p.add_mutually_exclusive_group()
    mode.add_argument("--exact", dest="math", action="store_const", const="exact",
                      help="fdlibm math: bit-identical to Java TeamBots (the default)")
    mode.add_argument("--fast", dest="math", action="store_const", const="fast",
                      help="the platform's math library: faster, statistically equal games")
    p.add_argument("--strict", action="store_true", help="turn .dsc warnings into errors")
    p.add_argument("--block-comments", action="store_true",
                   help="treat /* ... */ as comments (TeamBots keeps their content live)")
    p.add_argument("--skip-extra-args", action="store_true",
                   help="skip extra numbers after a statement's last argument (containment fork files)")


def parse_sets(items: list[str]) -> dict[str, str]:
    out = {}
    for item in items:
        key, sep, value = item.partition("=")
        if not sep or not key:
            raise TbsimError(f"--set {item!r}: expected KEY=VALUE")
        out[key] = value
    return out


def load_scene(args: argparse.Namespace) -> Any:
    from tbsim import dsc

    scene = dsc.load(
        args.file,
        strict=getattr(args, "strict", False),
        block_comments=getattr(args, "block_comments", False),
        skip_extra_args=getattr(args, "skip_extra_args", False),
    )
    for w in scene.warnings:
        print(w.format(), file=sys.stderr)
    return scene


def make_kernel(args: argparse.Namespace, scene: Any = None) -> Any:
    from tbsim.kernel import DEFAULT_MATH, Kernel
    from tbsim.plugins import build_registry, make_plugin_manager

    if scene is None:
        scene = load_scene(args)
    pm = make_plugin_manager()
    registry = build_registry(pm, paths=args.path)
    if getattr(args, "strict", False):
        from tbsim.kernel.names import scene_name_warnings

        for w in scene_name_warnings(scene, registry):  # the loader only logs these
            raise TbsimError(w.message, w.pos, w.source_line)
    return Kernel(
        scene,
        registry=registry,
        plugin_manager=pm,
        math=args.math or DEFAULT_MATH,
        seed=args.seed,
        timeout=args.timeout,
        trials=args.trials,
        options=parse_sets(args.set),
    )
