"""``tbsim plugins``: every registered name, its kind and where it came from.

``--describe NAME`` prints one class's kind, Java name and aliases, what the numbers of the
statement that places it mean for it, the ``dictionary``/``--set`` options it reads and its
docstring; ``--catalogue`` prints that for every class (docs/catalogue.md is its output for the
built-in classes, with installed plugins left out).
"""

from __future__ import annotations

import argparse
import json

from tbsim.commands._common import add_json, add_path


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("plugins", help="list registered objects, robots and control systems",
                       description="List the registered classes, or describe one or all of them.")
    add_path(p)
    add_json(p, "print the names (or the description) as JSON")
    what = p.add_mutually_exclusive_group()
    what.add_argument("--describe", metavar="NAME",
                      help="describe one class: kind, Java name, arguments, options, docstring")
    what.add_argument("--catalogue", action="store_true",
                      help="describe every class as Markdown (docs/catalogue.md is the built-ins')")
    p.add_argument("--builtin-only", action="store_true",
                   help="leave out installed (entry-point) plugins, as docs/catalogue.md does")
    p.set_defaults(func=plugins)


def plugins(args: argparse.Namespace) -> int:
    from tbsim.plugins import build_registry, make_plugin_manager

    pm = make_plugin_manager(autoload=False if args.builtin_only else None)
    registry = build_registry(pm, paths=args.path)
    if args.describe or args.catalogue:
        from tbsim.commands._catalogue import catalogue_markdown, describe, format_description

        if args.catalogue:
            print(catalogue_markdown(registry), end="")
            return 0
        found = describe(registry, args.describe)
        print(json.dumps(found, indent=2) if args.json else format_description(found), end="\n"
              if args.json else "")
        return 0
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
