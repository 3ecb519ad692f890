"""What a registered class is, for ``tbsim plugins --describe NAME`` and docs/catalogue.md.

A description says a class's kind, its Java name and aliases, which .dsc statement places it and
what each of that statement's numbers means *for this class* (the generic meaning, overridden by
the notes below or by the class's own ``dsc_arguments`` mapping), the options it declares
(:mod:`tbsim.plugins.options`), and its docstring. docs/catalogue.md is ``tbsim plugins
--catalogue`` for the built-in classes; a test keeps the two equal.
"""

from __future__ import annotations

import inspect
import sys
from typing import Any

from tbsim.dsc.directives import ARGUMENTS
from tbsim.errors import TbsimError
from tbsim.plugins.options import declared_options, did_you_mean

__all__ = ["catalogue_markdown", "describe", "format_description"]

#: What a statement's arguments mean in general.
GENERIC = {
    "object": {
        "class": "this class", "x": "x of its centre (m)", "y": "y of its centre (m)",
        "theta": "heading (radians)", "radius": "radius (m)", "colour1": "colour (xRRGGBB)",
        "colour2": "second colour (outline)",
        "visionclass": "the vision channel robots' sensors see it on",
    },
    "linearobject": {
        "class": "this class", "x1": "one end, x (m)", "y1": "one end, y (m)",
        "x2": "other end, x (m)", "y2": "other end, y (m)", "radius": "half-width (m)",
        "colour1": "colour (xRRGGBB)", "colour2": "second colour (outline)",
        "visionclass": "the vision channel robots' sensors see it on",
    },
    "robot": {
        "robotclass": "this class (the body)", "controlclass": "the control system that drives it",
        "x": "x of its start (m)", "y": "y of its start (m)", "theta": "start heading (radians)",
        "colour1": "colour (xRRGGBB)", "colour2": "second colour",
        "visionclass": "the vision channel other robots see it on (its team)",
    },
}

_REFEREE = {"x": "unused", "y": "unused", "theta": "unused", "radius": "unused",
            "colour1": "unused (it draws nothing)", "colour2": "unused",
            "visionclass": "unused (0); it must be the last object of the scene"}

#: Per-class meanings that differ from the generic ones (what the class's init() does with them).
NOTES: dict[str, dict[str, str]] = {
    "EDU.gatech.cc.is.abstractrobot.SocSmallSim": {
        "x": "only its sign counts: x < 0 plays West (attacks the East goal); the robot starts at"
             " its side's kick-off spot for player number id mod 5",
        "y": "unused (the kick-off spot decides)", "theta": "unused (it faces the goal it attacks)",
        "visionclass": "its team as the other robots see it (1 and 2 in the stock files)",
    },
    "EDU.gatech.cc.is.simulation.GolfBallSim": {
        "radius": "the ball's radius (m; 0.02 in the stock files)",
        "visionclass": "3 makes it the ball: SocSmall robots take the first object of class 3",
    },
    "EDU.gatech.cc.is.simulation.GolfBallNoiseSim": {
        "radius": "the ball's radius (m; 0.02 in the stock files)",
        "visionclass": "3 makes it the ball: SocSmall robots take the first object of class 3",
    },
    "EDU.gatech.cc.is.simulation.SocFieldSmallSim": {
        "x": "unused (the field is fixed: walls at x = ±1.37, y = ±0.7625)", "y": "unused",
        "theta": "unused", "radius": "unused", "colour1": "unused (the markings are white)",
        "colour2": "unused",
    },
    "EDU.gatech.cc.is.simulation.ObstacleInvisibleSim": {
        "visionclass": "unused by vision: robots bump into it but do not see it",
    },
    "EDU.cmu.cs.coral.simulation.PolygonObstacleSim": {
        "radius": "half the side of the square it is (corners at ±radius, turned by theta)",
        "theta": "the square's rotation (radians)",
    },
    "EDU.gatech.cc.is.abstractrobot.SimpleN150Sim": {
        "theta": "start heading of the body and the turret (radians)"},
    "EDU.gatech.cc.is.abstractrobot.MultiForageN150Sim": {
        "theta": "start heading of the body and the turret (radians)"},
    "EDU.cmu.cs.coral.abstractrobot.NetNodeSim": {"theta": "unused (a node is a 0.5 m disc)"},
    "tbsim.scenarios.ShootingReferee": _REFEREE,
    "tbsim.scenarios.InterceptionReferee": _REFEREE,
}


def _class_of(factory: Any) -> Any:
    resolve = getattr(factory, "resolve", None)
    return resolve() if callable(resolve) and not isinstance(factory, type) else factory


def _doc(cls: Any) -> str:
    """The class's own docstring, else its module's (never an inherited one)."""
    own = cls.__dict__.get("__doc__") if isinstance(cls, type) else None
    if not own:
        module = sys.modules.get(getattr(cls, "__module__", ""), None)
        own = getattr(module, "__doc__", None) or ""
    return inspect.cleandoc(own) if own else ""


def _statement(kind: str, cls: Any) -> str | None:
    if kind == "robot":
        return "robot"
    if kind == "object":
        return "linearobject" if hasattr(cls, "init_linear") else "object"
    return None


def describe(registry: Any, name: str) -> dict[str, Any]:
    """Everything ``--describe`` prints about the class registered as ``name`` (JSON-able)."""
    entries = registry.entries()
    match = [e for e in entries if e.name == name]
    if not match:
        close = did_you_mean(name, [e.name for e in entries])
        hint = f"; did you mean {', '.join(repr(c) for c in close)}?" if close else ""
        raise TbsimError(f"no registered class is called {name!r} (tbsim plugins lists them){hint}")
    entry = match[0]
    canonical = entry.alias_of or entry.name
    main = next(e for e in entries if e.name == canonical and e.kind == entry.kind)
    aliases = [e.name for e in entries if e.kind == entry.kind and e.alias_of == canonical]
    cls = _class_of(main.factory)
    statement = _statement(entry.kind, cls)
    arguments = []
    if statement is not None:
        notes = {**NOTES.get(canonical, {}), **(getattr(cls, "dsc_arguments", None) or {})}
        for arg, _ in ARGUMENTS[statement]:
            arguments.append({"name": arg, "meaning": notes.get(arg, GENERIC[statement][arg])})
    opts = declared_options(cls)
    return {
        "name": canonical,
        "kind": entry.kind,
        "java_name": getattr(cls, "java_name", None) or canonical,
        "aliases": aliases,
        "python": f"{cls.__module__}.{cls.__qualname__}" if isinstance(cls, type) else repr(cls),
        "origin": main.origin,
        "statement": statement,
        "arguments": arguments,
        "robot_kind": getattr(cls, "robot_kind", None) if entry.kind == "control" else None,
        "options": None if opts is None else [
            {"name": o.name, "type": o.type_text(), "default": o.default_text(), "help": o.help}
            for o in opts],
        "doc": _doc(cls),
    }


def _cell(text: str) -> str:
    return str(text).replace("|", "\\|")


def format_description(d: dict[str, Any], heading: str = "") -> str:
    """A description as Markdown text (``heading``: '## ' for the catalogue, '' for the terminal)."""
    lines = [f"{heading}{d['name']}", ""]
    kind = {"object": "simulated object", "robot": "robot body", "control": "control system"}[d["kind"]]
    lines.append(f"* kind: {kind} ({d['kind']})")
    if d["java_name"] != d["name"]:
        lines.append(f"* Java name: {d['java_name']}")
    if d["aliases"]:
        lines.append(f"* also called: {', '.join(d['aliases'])}")
    lines.append(f"* Python class: {d['python']}")
    if d["kind"] == "control":
        drives = f"{d['robot_kind']} robots" if d["robot_kind"] else "any robot"
        lines.append(f"* placed as the control class of a `robot` line; drives {drives}")
    else:
        lines.append(f"* placed with: `{d['statement']} {d['name']} "
                     + " ".join(a["name"] for a in d["arguments"][1:]) + "`")
        lines.append("")
        lines.append("| argument | meaning for this class |")
        lines.append("|---|---|")
        for a in d["arguments"]:
            lines.append(f"| {a['name']} | {_cell(a['meaning'])} |")
    lines.append("")
    if d["options"] is None:
        lines.append("Options: not declared, so `tbsim check` cannot check the `dictionary` keys"
                     " of a scene that uses this class.")
    elif not d["options"]:
        lines.append("Options: none (it reads no `dictionary` or `--set` key).")
    else:
        lines.append("Options (`dictionary KEY VALUE` or `--set KEY=VALUE`):")
        lines.append("")
        lines.append("| key | type | default | meaning |")
        lines.append("|---|---|---|---|")
        for o in d["options"]:
            lines.append(f"| {o['name']} | {_cell(o['type'])} | {_cell(o['default'])} |"
                         f" {_cell(o['help'])} |")
    if d["doc"]:
        lines += ["", *(("    " + line).rstrip() for line in d["doc"].splitlines())]
    return "\n".join(lines) + "\n"


def catalogue_markdown(registry: Any) -> str:
    """docs/catalogue.md: every class the registry holds, by kind, in registration order."""
    parts = [
        "# Catalogue of the built-in classes",
        "",
        "Everything a .dsc scene can place: simulated objects (`object`, `linearobject`), robot",
        "bodies and control systems (`robot`). Generated by `tbsim plugins --catalogue` (do not edit;",
        "regenerate it after adding a class). `tbsim plugins --describe NAME` prints one entry.",
        "The statements themselves are described in [dsc.md](dsc.md).",
        "",
    ]
    titles = {"object": "Simulated objects", "robot": "Robot bodies", "control": "Control systems"}
    for kind in ("object", "robot", "control"):
        parts += [f"# {titles[kind]}", ""]
        for entry in registry.entries():
            if entry.kind == kind and entry.alias_of is None:
                parts.append(format_description(describe(registry, entry.name), "## "))
    return "\n".join(parts).rstrip() + "\n"
