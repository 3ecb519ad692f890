"""Bare class names that more than one domain provides, resolved openly.

TeamBots ran each domain from its own directory, so a bare name in a ``.dsc`` (``forage``,
``SchemaDemo``) meant the class in that directory. tbsim registers such classes qualified by
domain (``Forage.forage``, ``ForageAAAI97.forage``) and resolves a bare name in this order:

1. the class of the domain named by the ``.dsc``'s folder (as Java's class path did);
2. the registration of the bare name itself, if it fits the robot;
3. a same-named domain class that fits the robot.

Rule 1 is what TeamBots did and needs no comment. When rule 2 or 3 picks among two or more
classes that would all fit, the choice is a guess (a copy of ``ForageAAAI97/forage.dsc`` kept in
another folder would silently run the Forage domain's forager), so :func:`resolve_control` says
which one it chose and why; the loader logs that as a warning, ``tbsim check`` lists it and
``--strict`` makes it an error. A qualified name is never ambiguous.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

from tbsim.errors import TbsimWarning

if TYPE_CHECKING:
    from tbsim.dsc.model import Scene
    from tbsim.plugins.registry import Registry

__all__ = ["Resolution", "accepts", "resolve_control", "scene_name_warnings"]


@dataclass(frozen=True)
class Resolution:
    """The factory chosen for a name, under which registered name, and why if it was a guess."""

    factory: Callable[[], object]
    chosen: str
    note: str | None = None


def accepts(control: object, robot: object) -> bool:
    """Whether a control system (class, lazy factory or instance) is written for this robot's type.

    A control system names one robot interface (``robot_kind``, None = any); a robot lists the
    interfaces it implements (``robot_kinds``, default just its ``robot_kind``).
    """
    resolve = getattr(control, "resolve", None)
    if callable(resolve) and not isinstance(control, type):
        control = resolve()  # a plugins.lazy factory
    wanted = getattr(control, "robot_kind", None)
    if wanted is None:
        return True
    have = getattr(robot, "robot_kinds", None) or (getattr(robot, "robot_kind", None),)
    return wanted in have


def _same_bare(registry: "Registry", kind: str, name: str) -> list[str]:
    """Registered names of ``kind`` whose last dotted part is ``name`` (the name itself first)."""
    names = registry.names(kind)
    found = [n for n in names if n == name]
    found += [n for n in names if "." in n and n.rsplit(".", 1)[-1] == name]
    return found


def _distinct(registry: "Registry", kind: str, names: list[str]) -> dict[int, str]:
    """One registered name per distinct factory (aliases of one class count once)."""
    out: dict[int, str] = {}
    for n in names:
        factory = registry.lookup(kind, n)
        target = getattr(factory, "target", factory)  # lazy factories by their import target
        key = id(target) if not isinstance(target, str) else hash(target)
        out.setdefault(key, n)
    return out


def resolve_control(registry: "Registry", name: str, robot: object, scene_path: str) -> Resolution | None:
    """The control system a robot line's ``name`` means (None if no registered name matches:
    the caller then reports the unknown class)."""
    if "." in name:
        factory = registry.lookup("control", name)
        return Resolution(factory, name) if factory is not None else None
    domain = Path(scene_path).parent.name
    qualified = f"{domain}.{name}"
    if domain.isidentifier() and qualified in registry.names("control"):
        return Resolution(registry.lookup("control", qualified), qualified)  # type: ignore[arg-type]
    factory = registry.lookup("control", name)  # may load from a --path directory
    candidates = _same_bare(registry, "control", name)
    fitting = [n for n in candidates if accepts(registry.lookup("control", n), robot)]
    if factory is not None and (accepts(factory, robot) or not fitting):
        chosen = name
        why = f"'{name}' is registered as its alias"
    elif fitting:
        chosen = fitting[0]
        factory = registry.lookup("control", chosen)
        why = "it is the first registered one written for this robot type"
    else:
        return None
    distinct = _distinct(registry, "control", fitting)
    if len(distinct) < 2:
        return Resolution(factory, chosen)  # type: ignore[arg-type]
    meant = _canonical(registry, chosen)
    options = sorted({_canonical(registry, n) for n in distinct.values()})
    folder = f"folder '{domain}'" if domain else "folder"
    note = (
        f"bare control-system name '{name}' could mean {' or '.join(options)}; chose {meant} "
        f"because {why} and the file's {folder} is not one of those domains; "
        f"write the qualified name to choose"
    )
    return Resolution(factory, chosen, note)  # type: ignore[arg-type]


def _canonical(registry: "Registry", name: str) -> str:
    """The qualified name a registered alias stands for (the name itself otherwise)."""
    for reg in registry.entries():
        if reg.kind == "control" and reg.name == name and reg.alias_of:
            return reg.alias_of
    return name


def resolve_object(registry: "Registry", kind: str, name: str) -> str | None:
    """A note when a bare object or robot name has two or more distinct registrations."""
    if "." in name:
        return None
    distinct = _distinct(registry, kind, _same_bare(registry, kind, name))
    if len(distinct) < 2 or name not in registry.names(kind):
        return None
    others = [n for n in distinct.values() if n != name]
    return (
        f"bare {kind} name '{name}' could be {', '.join(sorted([name] + others))}; chose {name} "
        f"because it is the bare name's own registration; write the qualified name to choose"
    )


def scene_name_warnings(scene: "Scene", registry: "Registry") -> list[TbsimWarning]:
    """A warning at every line whose bare class name :func:`resolve_control` (or the object rule)
    had to guess, in file order; unknown names are left to the loader's error."""
    from tbsim.dsc.model import LinearObjectEntity, ObjectEntity, RobotEntity

    out: list[TbsimWarning] = []
    for e in scene.entities:
        if isinstance(e, RobotEntity):
            note = resolve_object(registry, "robot", e.robot_class)
            if note:
                out.append(TbsimWarning(note, e.pos, scene.source_line(e.pos)))
            robot_factory = registry.lookup("robot", e.robot_class)
            if robot_factory is None:
                continue
            res = resolve_control(registry, e.control_class, robot_factory(), scene.path)
            if res is not None and res.note:
                out.append(TbsimWarning(res.note, e.control_pos, scene.source_line(e.control_pos)))
        elif isinstance(e, (ObjectEntity, LinearObjectEntity)):
            note = resolve_object(registry, "object", e.class_name)
            if note:
                out.append(TbsimWarning(note, e.pos, scene.source_line(e.pos)))
    return out
