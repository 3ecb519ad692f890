"""``tbsim plugins``: every registered name, its kind and where it came from."""

from __future__ import annotations

import argparse
import json

from tbsim.commands._common import add_json, add_path


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("plugins", help="list registered objects, robots and control systems")
    add_path(p)
    add_json(p, "print the names as JSON")
    p.set_defaults(func=plugins)


def plugins(args: argparse.Namespace) -> int:
    from tbsim.plugins import build_registry

    registry = build_registry(paths=args.path)
    rows = [
        {"kind": r.kind, "name": r.name, "origin": r.origin, "alias_of": r.alias_of}
        for r in registry.entries()
    ]
    if args.json:
        print(json.dumps(rows, indent=2))
        return 0
    width = max((len(r["name"]) for r in rows), default=4)
    for r in rows:
        alias = f"  (alias of {r['alias_of']})" if r["alias_of"] else ""
        print(f"{r['kind']:<8} {r['name']:<{width}}  {r['origin']}{alias}")
    return 0
