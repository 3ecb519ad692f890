"""``tbsim check FILE... [--strict] [--json]``: parse .dsc files and give a verdict for each.

One verdict per file: ``FILE: ok (N entities)`` followed by its warnings (indented), or its error
as ``FILE:LINE:COL: error: message`` with the line and a caret. Exit 0 when every file parsed,
2 otherwise. ``--json`` prints the parsed models instead.
"""

from __future__ import annotations

import argparse
import json
import sys
from typing import Any

from tbsim.commands._common import add_json, add_reading, add_strict
from tbsim.dsc import load
from tbsim.errors import TbsimError


def register(subparsers: Any) -> None:
    parser = subparsers.add_parser(
        "check",
        help="parse .dsc description files and report what is wrong and where",
        description="Parse TeamBots .dsc files as TeamBots 2.0e reads them; report each verdict.",
    )
    parser.add_argument("files", nargs="+", metavar="FILE", help=".dsc files to check")
    add_strict(parser, "treat warnings as errors")
    add_json(parser, "print the parsed scenes as JSON")
    add_reading(parser)
    parser.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    failed = 0
    results: list[dict[str, Any]] = []
    for name in args.files:
        try:
            scene = load(
                name,
                strict=args.strict,
                block_comments=args.block_comments,
                skip_extra_args=args.skip_extra_args,
            )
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
