"""Typo and type checks for a scene's ``dictionary`` keys and ``--set`` values.

Every class of the scene is resolved as ``tbsim run`` resolves it, and its declared options
(:mod:`tbsim.plugins.options`) are collected. A key that some class declares has its value
checked against that class's type (a wrong type is an error at the value). A key that no class
declares is reported as *read by nothing*, with a did-you-mean, only when every class of the
scene declares its options; otherwise the key cannot be checked, and the report says which
classes are undeclared. ``strict`` makes read-by-nothing keys errors.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from tbsim.errors import SourcePos, TbsimError, TbsimWarning
from tbsim.plugins.options import Option, declared_options, did_you_mean, option_problem

__all__ = ["OptionReport", "check_options", "comment_cut_warning", "scene_classes"]


@dataclass
class OptionReport:
    """What the option check found: warnings, errors, and what it could not check."""

    warnings: list[TbsimWarning] = field(default_factory=list)
    errors: list[TbsimError] = field(default_factory=list)
    #: (class name as the scene writes it, where) for classes that do not declare their options
    undeclared: list[tuple[str, SourcePos | None]] = field(default_factory=list)
    #: keys no declared class reads, that an undeclared class might
    unchecked: list[str] = field(default_factory=list)

    def note(self) -> str | None:
        """One line saying which keys could not be checked and why, or None."""
        if not self.unchecked:
            return None
        names = ", ".join(dict.fromkeys(name for name, _ in self.undeclared))
        keys = ", ".join(self.unchecked)
        return (f"note: option key{'s' if len(self.unchecked) > 1 else ''} {keys} not checked:"
                f" {names} {'do' if len(self.undeclared) > 1 else 'does'} not declare the options"
                " it reads")


def scene_classes(scene: Any, registry: Any) -> list[tuple[str, Any, SourcePos | None]]:
    """Each distinct class of the scene as (name as written, class, position of first use).

    Classes that cannot be resolved are left out (``tbsim check`` reports those separately).
    """
    from tbsim.dsc.model import RobotEntity
    from tbsim.kernel.loader import _class_of, _control_factory

    found: dict[int, tuple[str, Any, SourcePos | None]] = {}

    def add(name: str, cls: Any, pos: SourcePos | None) -> None:
        found.setdefault(id(cls), (name, cls, pos))

    for e in scene.entities:
        try:
            if isinstance(e, RobotEntity):
                robot = _class_of(registry.resolve("robot", e.robot_class, e.pos))
                add(e.robot_class, robot, e.pos)
                control = _class_of(_control_factory(registry, robot, e, scene))
                add(e.control_class, control, e.control_pos)
            else:
                add(e.class_name, _class_of(registry.resolve("object", e.class_name, e.pos)), e.pos)
        except TbsimError:
            continue
    return list(found.values())


def _positions(scene: Any, key: str) -> tuple[SourcePos | None, SourcePos | None, str | None]:
    """Where a dictionary key and its value stand."""
    spans = scene.dictionary_spans(key) if hasattr(scene, "dictionary_spans") else None
    if spans is None:
        return None, None, None
    return spans.key, spans.value, spans.line


def comment_cut_warning(scene: Any, key: str, value: str) -> TbsimWarning | None:
    """A warning when a ``/`` cut a dictionary value short: TeamBots reads it as the start of a
    comment (so does tbsim), which turns ``results/run000.npz`` into ``results``."""
    spans = scene.dictionary_spans(key) if hasattr(scene, "dictionary_spans") else None
    if spans is None or spans.comment_cut is None:
        return None
    rest = (spans.line or "")[spans.comment_cut.col - 1:].split()[0] if spans.line else "/"
    meant = (value + rest) if value else rest
    return TbsimWarning(
        f"dictionary {key}: the value is read as {value!r}: a / starts a comment in a .dsc file "
        f"(as in TeamBots); quote the value to keep it whole: \"{meant}\"", spans.comment_cut,
        spans.line)


def check_options(scene: Any, registry: Any, sets: dict[str, str] | None = None,
                  *, strict: bool = False, label: str = "--set",
                  spelled: dict[str, str] | None = None) -> OptionReport:
    """Check the scene's ``dictionary`` entries and the ``--set`` values ``sets`` (named
    ``label`` in messages: the Python API calls them ``option``). ``spelled`` gives, by key,
    how the user wrote a value that came from a flag of its own (``--gamma 1.5``)."""
    report = OptionReport()
    declarations: list[tuple[str, tuple[Option, ...]]] = []
    for name, cls, pos in scene_classes(scene, registry):
        opts = declared_options(cls)
        if opts is None:
            report.undeclared.append((name, pos))
        else:
            declarations.append((name, opts))
    known = [o.name for _, opts in declarations for o in opts]
    entries: list[tuple[str, str, str]] = [(k, v, "dictionary") for k, v in scene.settings.dictionary]
    entries += [(k, v, "--set") for k, v in (sets or {}).items()]
    for key, value, origin in entries:
        if origin == "dictionary":
            key_pos, value_pos, line = _positions(scene, key)
            what = f"dictionary {key}"
            cut = comment_cut_warning(scene, key, value)
            if cut is not None:
                report.warnings.append(cut)
        else:
            key_pos = value_pos = None
            line = None
            what = (spelled or {}).get(key) or f"{label} {key}={value}"
        readers = [(owner, o) for owner, opts in declarations for o in opts if o.name == key]
        if readers:
            for owner, option in readers:
                problem = option_problem(option, value)
                if problem is not None:
                    report.errors.append(TbsimError(
                        f"{what}: value {value!r}: {problem} ({owner} reads {key} as"
                        f" {option.type_text()})", value_pos, line))
                    break
            continue
        if report.undeclared:
            report.unchecked.append(key)
            continue
        close = did_you_mean(key, known)
        hint = (f"; did you mean {', '.join(repr(c) for c in close)}?" if close else
                " (tbsim plugins --describe CLASS lists the options a class reads)")
        message = f"{what}: nothing in this scene reads the option {key!r}{hint}"
        if strict:
            report.errors.append(TbsimError(message + " [--strict]", key_pos, line))
        else:
            report.warnings.append(TbsimWarning(message, key_pos, line))
    return report
