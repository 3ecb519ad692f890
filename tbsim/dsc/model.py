"""The parsed scene: plain, typed, immutable values that the kernel builds a world from.

Entities keep **file order**, because the kernel hands out object ids and seeds in that order
(spec §2.8). Colours are ints ``0xRRGGBB`` (TeamBots keeps the low 24 bits, opaque). Integers are
the Java casts of the numbers (seed, timestep, timeout, trials, vision classes, window size).
Every value converts to plain JSON with ``to_json_dict()`` for ``tbsim check --json``.
"""

from __future__ import annotations

import re
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any, ClassVar, Union

from tbsim.errors import SourcePos, TbsimWarning


@dataclass(frozen=True)
class DictionarySpans:
    """Positions on a ``dictionary`` line: the key, the value (the key's, if it has none), the
    ``/`` that cut the value short (None if nothing did), and the line's text (None if unknown)."""

    key: SourcePos
    value: SourcePos
    comment_cut: SourcePos | None
    line: str | None

#: TeamBots' object array (and control-system array) holds 1000 entries (spec §2.8): it crashes on
#: entity 1001. ``tbsim check`` warns at the entity, and the loader refuses such a scene.
MAX_ENTITIES = 1000


def rgb(colour: int) -> tuple[int, int, int]:
    """Split a colour ``0xRRGGBB`` into ``(r, g, b)``, each 0-255."""
    return (colour >> 16) & 0xFF, (colour >> 8) & 0xFF, colour & 0xFF


def colour_text(colour: int) -> str:
    """A colour as TeamBots files write it: ``x009000``."""
    return f"x{colour & 0xFFFFFF:06X}"


def _pos_json(pos: SourcePos | None) -> dict[str, Any] | None:
    if pos is None:
        return None
    return {"file": pos.file, "line": pos.line, "col": pos.col}


def warning_json(warning: TbsimWarning) -> dict[str, Any]:
    """A warning as JSON: its message and where it points."""
    return {"message": warning.message, "pos": _pos_json(warning.pos)}


@dataclass(frozen=True, slots=True)
class Settings:
    """The scalar directives of a scene, with TeamBots' defaults (spec §1, §2.7)."""

    bounds: tuple[float, float, float, float] = (-5.0, 5.0, -5.0, 5.0)  # left right bottom top
    seed: int = -1
    timestep: int = 100  # ms; `timestep` and `maxtimestep` both set it
    timeout: int = -1  # ms; <= 0 means never
    trials: int = -1  # -1, 0 and 1 all mean one trial
    time: float = 1.0  # parsed, never used
    window_size: tuple[int, int] | None = None
    background: int = 0xFFFFFF
    graphics: bool = True
    view_robot_trails: bool = False
    view_robot_ids: bool = False
    view_robot_state: bool = False
    view_object_info: bool = False
    view_icons: bool = False
    vision_noise: tuple[float, float, int] = (0.0, 0.0, 31337)  # mean, stddev, seed
    dictionary: tuple[tuple[str, str], ...] = ()
    background_image: str | None = None
    #: The UCM tournament fork's values: logtime, logfilename, westname, eastname.
    metadata: tuple[tuple[str, str], ...] = ()

    @property
    def dictionary_map(self) -> dict[str, str]:
        """The shared robot dictionary (``TBDictionary``) as a dict."""
        return dict(self.dictionary)

    @property
    def metadata_map(self) -> dict[str, str]:
        return dict(self.metadata)

    def to_json_dict(self) -> dict[str, Any]:
        return {
            "bounds": list(self.bounds),
            "seed": self.seed,
            "timestep": self.timestep,
            "timeout": self.timeout,
            "trials": self.trials,
            "time": self.time,
            "window_size": list(self.window_size) if self.window_size else None,
            "background": colour_text(self.background),
            "graphics": self.graphics,
            "view_robot_trails": self.view_robot_trails,
            "view_robot_ids": self.view_robot_ids,
            "view_robot_state": self.view_robot_state,
            "view_object_info": self.view_object_info,
            "view_icons": self.view_icons,
            "vision_noise": list(self.vision_noise),
            "dictionary": dict(self.dictionary),
            "background_image": self.background_image,
            "metadata": dict(self.metadata),
        }


@dataclass(frozen=True, slots=True)
class ObjectEntity:
    """An ``object`` statement: ``init(x, y, theta, r, fg, bg, visionclass, id, seed)``."""

    kind: ClassVar[str] = "object"

    class_name: str
    x: float
    y: float
    theta: float
    radius: float
    fg: int
    bg: int
    vision_class: int
    pos: SourcePos

    def to_json_dict(self) -> dict[str, Any]:
        return {
            "kind": self.kind,
            "class_name": self.class_name,
            "x": self.x,
            "y": self.y,
            "theta": self.theta,
            "radius": self.radius,
            "fg": colour_text(self.fg),
            "bg": colour_text(self.bg),
            "vision_class": self.vision_class,
            "pos": _pos_json(self.pos),
        }


@dataclass(frozen=True, slots=True)
class LinearObjectEntity:
    """A ``linearobject`` statement (a wall, road or other segment from (x1, y1) to (x2, y2))."""

    kind: ClassVar[str] = "linearobject"

    class_name: str
    x1: float
    y1: float
    x2: float
    y2: float
    radius: float
    fg: int
    bg: int
    vision_class: int
    pos: SourcePos

    def to_json_dict(self) -> dict[str, Any]:
        return {
            "kind": self.kind,
            "class_name": self.class_name,
            "x1": self.x1,
            "y1": self.y1,
            "x2": self.x2,
            "y2": self.y2,
            "radius": self.radius,
            "fg": colour_text(self.fg),
            "bg": colour_text(self.bg),
            "vision_class": self.vision_class,
            "pos": _pos_json(self.pos),
        }


@dataclass(frozen=True, slots=True)
class RobotEntity:
    """A ``robot`` statement: a robot body class and the control system that drives it."""

    kind: ClassVar[str] = "robot"

    robot_class: str
    control_class: str
    x: float
    y: float
    theta: float
    fg: int
    bg: int
    vision_class: int
    pos: SourcePos  # the `robot` keyword
    control_pos: SourcePos  # the control-class token, where unknown classes are reported

    def to_json_dict(self) -> dict[str, Any]:
        return {
            "kind": self.kind,
            "robot_class": self.robot_class,
            "control_class": self.control_class,
            "x": self.x,
            "y": self.y,
            "theta": self.theta,
            "fg": colour_text(self.fg),
            "bg": colour_text(self.bg),
            "vision_class": self.vision_class,
            "pos": _pos_json(self.pos),
            "control_pos": _pos_json(self.control_pos),
        }


Entity = Union[ObjectEntity, LinearObjectEntity, RobotEntity]


def entity_seeds(
    entities: Sequence[Entity], first: int, resets: Mapping[int, int] | None = None
) -> tuple[list[tuple[int, int | None]], int]:
    """TeamBots' seed counter, the one rule both ``tbsim check`` and the loader follow (spec §2.8).

    Counting from ``first``, each object takes one seed and each robot two (body, then control
    system); ``resets`` maps an entity index to the value a ``seed`` statement just before it sets
    (a later one before the same entity wins). Returns per entity (seed, control seed or None),
    and the counter after the last entity (where the next trial's load continues).
    """
    resets = resets or {}
    counter = first
    seeds: list[tuple[int, int | None]] = []
    for index, entity in enumerate(entities):
        counter = resets.get(index, counter)
        if isinstance(entity, RobotEntity):
            seeds.append((counter, counter + 1))
            counter += 2
        else:
            seeds.append((counter, None))
            counter += 1
    return seeds, counter


@dataclass(frozen=True, slots=True)
class Scene:
    """A parsed .dsc file: its settings, its entities in file order, and what was odd about it."""

    path: str
    settings: Settings
    entities: tuple[Entity, ...]
    warnings: tuple[TbsimWarning, ...] = ()
    #: Every `seed` statement as (number of entities before it, its value). TeamBots' seed
    #: counter is an ordinary statement: entities before a `seed` count from -1 (spec §2.8).
    seed_statements: tuple[tuple[int, int], ...] = field(default=())
    #: For each setting a statement set: (Settings field name, where that statement's keyword is).
    setting_positions: tuple[tuple[str, SourcePos], ...] = field(default=())
    #: For each ``dictionary`` key: where the statement that set it (the last one) stands.
    dictionary_positions: tuple[tuple[str, SourcePos], ...] = field(default=())
    #: The file's text as parsed (line ends normalised), one string per line, for error excerpts.
    source_lines: tuple[str, ...] = field(default=(), repr=False, compare=False)

    def source_line(self, pos: SourcePos | None) -> str | None:
        """The text of the line ``pos`` points at (in this scene's file), for error excerpts."""
        if pos is None or pos.file != self.path or not 1 <= pos.line <= len(self.source_lines):
            return None
        return self.source_lines[pos.line - 1]

    def dictionary_spans(self, key: str) -> DictionarySpans | None:
        """Where the (last) ``dictionary KEY VALUE`` line stands: its key, its value, and a
        ``/`` that cut the value short, or None if the key came from no line of this file."""
        pos = dict(self.dictionary_positions).get(key)
        if pos is None:
            return None
        line = self.source_line(pos)
        if line is None:
            return DictionarySpans(pos, pos, None, None)
        value = r"((?:\"[^\"]*\"|'[^']*'|[^/\"'])*)"  # up to a "/" outside quotes
        m = re.compile(r"dictionary[ \t]+(" + re.escape(key) + r")([ \t]*)" + value).match(
            line, pos.col - 1)
        if m is None:
            return DictionarySpans(pos, pos, None, line)
        key_pos = SourcePos(pos.file, pos.line, m.start(1) + 1)
        value_pos = SourcePos(pos.file, pos.line, m.start(3) + 1) if m.group(3).strip() else key_pos
        cut = None
        rest = line[m.end():]
        # a "/" starts a comment (TeamBots' tokenizer): a single "/" followed by more text, glued
        # to the value or standing where the value should be, most likely meant a path
        glued = bool(m.group(3)) and not m.group(3)[-1].isspace()
        if rest.startswith("/") and len(rest) > 1 and rest[1] not in "/* \t" and (
                glued or not m.group(3).strip()):
            cut = SourcePos(pos.file, pos.line, m.end() + 1)
        return DictionarySpans(key_pos, value_pos, cut, line)

    def settings_pos(self, name: str) -> SourcePos | None:
        """Where the statement that set ``Settings.<name>`` stands (the last one), or None."""
        return dict(self.setting_positions).get(name)

    @property
    def objects(self) -> tuple[ObjectEntity | LinearObjectEntity, ...]:
        """The entities that are not robots (``object`` and ``linearobject``), in file order."""
        return tuple(e for e in self.entities if not isinstance(e, RobotEntity))

    @property
    def robots(self) -> tuple[RobotEntity, ...]:
        return tuple(e for e in self.entities if isinstance(e, RobotEntity))

    def entity_seeds(self) -> tuple[tuple[int, int | None], ...]:
        """Per entity, the seed its ``init`` gets and (robots only) its control system's seed.

        The counter starts at -1 (or at a `seed` value where that statement stands) and each
        object takes one seed, each robot two: body, then control system (spec §2.8).
        """
        seeds, _ = entity_seeds(self.entities, -1, dict(self.seed_statements))
        return tuple(seeds)

    def to_json_dict(self) -> dict[str, Any]:
        entities = []
        for index, (entity, (seed, control_seed)) in enumerate(
            zip(self.entities, self.entity_seeds())
        ):
            item = {"id": index, **entity.to_json_dict(), "seed": seed}
            if control_seed is not None:
                item["control_seed"] = control_seed
            entities.append(item)
        return {
            "path": self.path,
            "settings": self.settings.to_json_dict(),
            "entities": entities,
            "warnings": [warning_json(w) for w in self.warnings],
        }
