"""``tbsim check FILE... [--strict] [--json]``: parse .dsc files and give a verdict for each.

One verdict per file: ``FILE: ok (N entities)`` followed by its warnings (indented), or its error
as ``FILE:LINE:COL: error: message`` with the line and a caret. Exit 0 when every file parsed,
2 otherwise. ``--json`` prints the parsed models instead.
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import sys
from typing import Any

from tbsim.dsc import load
from tbsim.errors import TbsimError
from tbsim.kernel.names import scene_name_warnings
from tbsim.plugins import build_registry, make_plugin_manager


def register(subparsers: Any) -> None:
    parser = subparsers.add_parser(
        "check",
        help="parse .dsc description files and report what is wrong and where",
        description="Parse TeamBots .dsc files as TeamBots 2.0e reads them; report each verdict.",
    )
    parser.add_argument("files", nargs="+", metavar="FILE", help=".dsc files to check")
    parser.add_argument("--strict", action="store_true", help="treat warnings as errors")
    parser.add_argument("--json", action="store_true", help="print the parsed scenes as JSON")
    parser.add_argument(
        "--block-comments",
        action="store_true",
        help="read /* ... */ as a block comment (TeamBots 2.0e does not)",
    )
    parser.add_argument(
        "--skip-extra-args",
        action="store_true",
        help="skip extra numbers after a statement's last argument (TeamBots 2.0e rejects them)",
    )
    parser.set_defaults(func=run)


def _with_name_warnings(scene: Any, registry: Any, strict: bool) -> Any:
    """The scene with the loader's ambiguous-name warnings added in line order (the first one
    raised as an error under ``strict``, as ``run --strict`` does)."""
    extra = scene_name_warnings(scene, registry)
    if not extra:
        return scene
    if strict:
        w = extra[0]
        raise TbsimError(w.message, w.pos, w.source_line)
    merged = sorted(scene.warnings + tuple(extra), key=lambda w: (w.pos.line, w.pos.col) if w.pos else (0, 0))
    return dataclasses.replace(scene, warnings=tuple(merged))


def run(args: argparse.Namespace) -> int:
    failed = 0
    results: list[dict[str, Any]] = []
    registry = build_registry(make_plugin_manager())
    for name in args.files:
        try:
            scene = load(
                name,
                strict=args.strict,
                block_comments=args.block_comments,
                skip_extra_args=args.skip_extra_args,
            )
            scene = _with_name_warnings(scene, registry, args.strict)
        except TbsimError as exc:
            failed += 1
            if args.json:
                pos = exc.pos
                where = {"file": pos.file, "line": pos.line, "col": pos.col} if pos else None
                results.append({"path": name, "ok": False, "error": exc.message, "pos": where})
                print(exc.format(), file=sys.stderr)
            elif exc.pos is None:
                print(f"{name}: error: {exc.message}")
            else:
                print(exc.format())
            continue
        if args.json:
            results.append({"ok": True, **scene.to_json_dict()})
            continue
        count = len(scene.entities)
        noun = "entity" if count == 1 else "entities"
        warned = len(scene.warnings)
        suffix = f", {warned} warning{'s' if warned != 1 else ''}" if warned else ""
        print(f"{name}: ok ({count} {noun}{suffix})")
        for warning in scene.warnings:
            print(_indent(warning.format()))
    if args.json:
        print(json.dumps(results if len(results) != 1 else results[0], indent=2))
    return 2 if failed else 0


def _indent(text: str) -> str:
    return "\n".join("  " + line for line in text.splitlines())
