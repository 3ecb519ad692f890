"""Every command-line option that more than one command takes, defined once.

A command builds its parser from these (``add_scene_options`` for the commands that load and run
one scene: run, snapshot, view; ``add_batch_options`` for batch and tournament; the single options
for learn and experiment), and turns parsed arguments into :mod:`tbsim.api` calls with
:func:`make_kernel`. Nothing below ``tbsim.commands`` sees argparse.
"""

from __future__ import annotations

import argparse
import sys
from typing import Any

from tbsim.errors import TbsimError


# -- single options ------------------------------------------------------------------------------

def add_file(p: argparse.ArgumentParser, metavar: str = "FILE.dsc",
             help: str = "the description file") -> None:
    p.add_argument("file", metavar=metavar, help=help)


def java_long(text: str) -> int:
    """An argparse type: an integer in a Java long's range (TeamBots' seed), never wrapped."""
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"invalid int value: {text!r}") from None
    if not -(1 << 63) <= value <= (1 << 63) - 1:
        raise argparse.ArgumentTypeError(
            f"seed {value} is out of range: a seed is a Java long, from {-(1 << 63)} to {(1 << 63) - 1}")
    return value


def add_seed(p: argparse.ArgumentParser, help: str = "override the scene's seed",
             default: int | None = None) -> None:
    p.add_argument("--seed", type=java_long, default=default, help=help)


def add_timeout(p: argparse.ArgumentParser) -> None:
    p.add_argument("--timeout", type=int, metavar="MS", help="override the scene's timeout (ms)")


def add_trials(p: argparse.ArgumentParser) -> None:
    p.add_argument("--trials", type=int, help="override the scene's number of trials")


def add_path(p: argparse.ArgumentParser) -> None:
    p.add_argument(
        "--path", action="append", default=[], metavar="DIR",
        help="directory whose modules may provide control systems (repeatable; like Java's classpath)",
    )


def add_set(p: argparse.ArgumentParser,
            help: str = "an option every control system sees, after the scene's dictionary (repeatable)",
            ) -> None:
    p.add_argument("--set", action="append", default=[], metavar="KEY=VALUE", help=help)


def add_math(p: argparse.ArgumentParser) -> None:
    mode = p.add_mutually_exclusive_group()
    mode.add_argument("--exact", dest="math", action="store_const", const="exact",
                      help="fdlibm math: bit-identical to Java TeamBots (the default)")
    mode.add_argument("--fast", dest="math", action="store_const", const="fast",
                      help="the platform's math library: faster, statistically equal games")


def add_strict(p: argparse.ArgumentParser, help: str = "turn .dsc warnings into errors") -> None:
    p.add_argument("--strict", action="store_true", help=help)


def add_reading(p: argparse.ArgumentParser) -> None:
    """How to read unusual .dsc files (both off by default, as TeamBots reads them)."""
    p.add_argument("--block-comments", action="store_true",
                   help="treat /* ... */ as comments (TeamBots keeps their content live)")
    p.add_argument("--skip-extra-args", action="store_true",
                   help="skip extra numbers after a statement's last argument (containment fork files)")


def add_jobs(p: argparse.ArgumentParser, help: str = "parallel games (default: all cores)") -> None:
    p.add_argument("--jobs", "-j", type=int, metavar="N", help=help)


def add_out(p: argparse.ArgumentParser, metavar: str, help: str) -> None:
    p.add_argument("--out", "-o", required=True, metavar=metavar, help=help)


def add_quiet(p: argparse.ArgumentParser) -> None:
    p.add_argument("--quiet", action="store_true", help="print nothing but errors")


def add_json(p: argparse.ArgumentParser, help: str = "print exactly one JSON object") -> None:
    p.add_argument("--json", action="store_true", help=help)


def add_scene_options(p: argparse.ArgumentParser) -> None:
    """The scene file and everything that changes how it is read and run (run, snapshot, view)."""
    add_file(p)
    add_seed(p)
    add_timeout(p)
    add_trials(p)
    add_path(p)
    add_set(p)
    add_math(p)
    add_strict(p)
    add_reading(p)


# -- turning arguments into API calls ------------------------------------------------------------

def check_jobs(args: argparse.Namespace) -> None:
    if getattr(args, "jobs", None) is not None and args.jobs < 1:
        raise TbsimError(f"--jobs {args.jobs}: must be at least 1")


def math_of(args: argparse.Namespace) -> str:
    from tbsim.kernel import DEFAULT_MATH

    return getattr(args, "math", None) or DEFAULT_MATH


def parse_sets(items: list[str]) -> dict[str, str]:
    out = {}
    for item in items:
        key, sep, value = item.partition("=")
        if not sep or not key:
            raise TbsimError(f"--set {item!r}: expected KEY=VALUE")
        out[key] = value
    return out


def load_scene(args: argparse.Namespace) -> Any:
    """The command's scene, its warnings printed to stderr."""
    from tbsim import api

    scene = api.load(
        args.file,
        strict=getattr(args, "strict", False),
        block_comments=getattr(args, "block_comments", False),
        skip_extra_args=getattr(args, "skip_extra_args", False),
    )
    for w in scene.warnings:
        print(w.format(), file=sys.stderr)
    return scene


def make_kernel(args: argparse.Namespace, scene: Any = None) -> Any:
    """The kernel :func:`tbsim.api.make_kernel` builds from the command's scene options."""
    from tbsim import api

    if scene is None:
        scene = load_scene(args)
    if getattr(args, "strict", False):
        from tbsim.kernel.names import scene_name_warnings
        from tbsim.plugins import build_registry, make_plugin_manager

        registry = build_registry(make_plugin_manager(), paths=args.path)
        for w in scene_name_warnings(scene, registry):  # the loader only logs these
            raise TbsimError(w.message, w.pos, w.source_line)
    options = parse_sets(args.set)
    kernel = api.build_kernel(
        scene,
        seed=args.seed,
        timeout=args.timeout,
        trials=args.trials,
        math=math_of(args),
        options=options,
        paths=args.path,
    )
    check_scene_options(kernel.scene, kernel.registry, options, getattr(args, "strict", False))
    return kernel


def check_scene_options(scene: Any, registry: Any, options: dict[str, str], strict: bool,
                        spelled: dict[str, str] | None = None) -> None:
    """Warn (stderr) about option keys nothing reads; raise for values of the wrong type
    (``spelled``: how the user wrote the values that came from flags of their own, by key)."""
    from tbsim.kernel.option_check import check_options
    from tbsim.errors import raise_all

    report = check_options(scene, registry, options, strict=strict, spelled=spelled)
    for w in report.warnings:
        print(w.format(), file=sys.stderr)
    raise_all(report.errors)
