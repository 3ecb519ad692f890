"""``tbsim check FILE... [--strict] [--json] [--path DIR] [--set K=V] [--syntax-only]``: will these
scenes run?

One verdict per file: ``FILE: ok (N entities)`` followed by its warnings (indented), or its errors
as ``FILE:LINE:COL: error: message`` with the line and a caret. Beyond parsing, every class name is
resolved as ``tbsim run`` would (plugins, ``--path`` directories, the domain directory), and
**every** class that cannot be loaded is reported at once, with the closest registered names;
then every ``dictionary`` key and ``--set`` value is checked against the options the scene's
classes declare (a key nothing reads is a warning with a did-you-mean, an error with ``--strict``;
a value of the wrong type is an error). ``--syntax-only`` stops after parsing. Exit 0 when every
file passed, 2 otherwise. ``--json`` prints the parsed models, or the errors, instead.
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import sys
from typing import Any

from tbsim.commands._common import add_json, add_path, add_reading, add_set, add_strict, parse_sets
from tbsim.dsc import load
from tbsim.dsc.model import warning_json
from tbsim.errors import TbsimError, TbsimErrors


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
    parser.add_argument("--syntax-only", action="store_true",
                        help="only parse; do not check that every class name can be loaded")
    add_path(parser)
    add_set(parser, "an option every control system would see, checked like a dictionary entry"
                    " (repeatable)")
    parser.set_defaults(func=run)


def _with_name_warnings(scene: Any, registry: Any, strict: bool) -> Any:
    """The scene with the loader's ambiguous-name warnings added in line order (the first one
    raised as an error under ``strict``, as ``run --strict`` does)."""
    from tbsim.kernel.names import scene_name_warnings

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
    registry = None
    sets = parse_sets(args.set)
    if not args.syntax_only:
        from tbsim.plugins import build_registry, make_plugin_manager

        registry = build_registry(make_plugin_manager(), paths=args.path)
    for name in args.files:
        try:
            scene = load(
                name,
                strict=args.strict,
                block_comments=args.block_comments,
                skip_extra_args=args.skip_extra_args,
            )
            if registry is not None:
                from tbsim.errors import raise_all
                from tbsim.kernel.loader import unresolved_classes

                raise_all(unresolved_classes(scene, registry))
                scene = _with_name_warnings(scene, registry, args.strict)
                from tbsim.kernel.option_check import check_options

                report = check_options(scene, registry, sets, strict=args.strict)
                raise_all(report.errors)
                extra, note = report.warnings, report.note()
            else:
                extra, note = [], None
        except TbsimError as exc:
            failed += 1
            errors = exc.errors if isinstance(exc, TbsimErrors) else [exc]
            if args.json:
                found = [{"error": e.message, "pos": _where(e)} for e in errors]
                results.append({"path": name, "ok": False, "error": errors[0].message,
                                "pos": _where(errors[0]), "errors": found})
                print(exc.format(), file=sys.stderr)
            else:
                for e in errors:
                    print(e.format() if e.pos is not None else f"{name}: error: {e.message}")
            continue
        warnings = sorted([*scene.warnings, *extra],
                          key=lambda w: (w.pos is None, w.pos.line if w.pos else 0,
                                         w.pos.col if w.pos else 0))
        if args.json:
            found = scene.to_json_dict()
            found["warnings"] = [warning_json(w) for w in warnings]
            if note:
                found["note"] = note
            results.append({"ok": True, **found})
            continue
        count = len(scene.entities)
        noun = "entity" if count == 1 else "entities"
        warned = len(warnings)
        suffix = f", {warned} warning{'s' if warned != 1 else ''}" if warned else ""
        print(f"{name}: ok ({count} {noun}{suffix})")
        for warning in warnings:
            print(_indent(warning.format()))
        if note:
            print(_indent(note))
    if args.json:
        print(json.dumps(results if len(results) != 1 else results[0], indent=2))
    return 2 if failed else 0


def _where(e: TbsimError) -> dict[str, Any] | None:
    pos = e.pos
    return {"file": pos.file, "line": pos.line, "col": pos.col} if pos else None


def _indent(text: str) -> str:
    return "\n".join("  " + line for line in text.splitlines())
