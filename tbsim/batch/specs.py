"""What one game of a batch is (RunSpec), what it gave (GameResult), and the helpers to build them.

A RunSpec is frozen and picklable: it is the task a worker receives, and the fields that decide a
game's outcome (scene file, seed, teams, options, math, timeout) also form the key that a resumed
batch uses to recognise runs it has already finished.
"""

from __future__ import annotations

import dataclasses
import re
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field
from typing import Any

from tbsim.errors import TbsimError

WEST, EAST = "west", "east"


def _freeze_options(options: Mapping[str, str] | Iterable[tuple[str, str]] | None) -> tuple[tuple[str, str], ...]:
    if options is None:
        return ()
    items = options.items() if isinstance(options, Mapping) else options
    return tuple((str(k), str(v)) for k, v in items)


@dataclass(frozen=True)
class RunSpec:
    """One game to play.

    ``file`` is the .dsc path (loaded by the worker unless ``scene`` is given; with both, the
    scene is played and ``file`` only labels it). ``seed``/``timeout`` override the scene's
    (None: keep the file's). ``west``/``east`` replace the control system of every robot on that
    side (robots with x < 0 in the file are West). ``options`` are control-system options on top
    of the scene's dictionary (a dict or pairs). ``paths`` are ``--path`` directories.
    ``record`` is where to write the game's HTML replay (None: no replay); it does not change
    the game, so it is not part of the game's identity.
    """

    file: str | None = None
    seed: int | None = None
    west: str | None = None
    east: str | None = None
    options: tuple[tuple[str, str], ...] = ()
    math: str = "exact"
    timeout: int | None = None
    paths: tuple[str, ...] = ()
    scene: Any = field(default=None, compare=False, repr=False)
    record: str | None = field(default=None, compare=False)

    def __post_init__(self) -> None:
        object.__setattr__(self, "options", _freeze_options(self.options))
        object.__setattr__(self, "paths", tuple(str(p) for p in self.paths))
        if self.file is None and self.scene is None:
            raise TbsimError("a RunSpec needs a .dsc file or a scene")

    @property
    def label(self) -> str:
        """The scene's name as rows show it: the file as given, or the scene's own path."""
        return self.file if self.file is not None else str(getattr(self.scene, "path", "<scene>"))

    def options_text(self) -> str:
        """Options as one canonical string (sorted ``k=v`` joined by ``;``) for rows and keys."""
        return ";".join(f"{k}={v}" for k, v in sorted(dict(self.options).items()))


@dataclass(frozen=True)
class GameResult:
    """One row of a batch: the game's identity, its outcome, and how it went."""

    index: int
    file: str
    seed: int
    west_team: str
    east_team: str
    options: str
    math: str
    timeout: int
    status: str  # ok | failed | timeout
    west_score: int | None = None
    east_score: int | None = None
    steps: int | None = None
    sim_time_ms: int | None = None
    wall_s: float = 0.0
    goals: tuple[tuple[int, int, int], ...] = ()
    error: str = ""

    @property
    def ok(self) -> bool:
        return self.status == "ok"

    @property
    def key(self) -> tuple[str, ...]:
        return run_key(self.file, self.seed, self.west_team, self.east_team, self.options,
                       self.math, self.timeout)


def run_key(file: str, seed: int, west: str, east: str, options: str, math: str, timeout: int) -> tuple[str, ...]:
    """The identity of a game: equal keys mean the same game (same score, same goals)."""
    return (str(file), str(seed), west, east, options, math, str(timeout))


# -- seeds -------------------------------------------------------------------------------------

_RANGE = re.compile(r"^\s*(-?\d+)\s*(?:-\s*(-?\d+)\s*)?$")


def parse_seeds(text: str) -> list[int]:
    """``"1-30"``, ``"3"``, ``"1,4,10-12"`` → the seeds in that order (duplicates dropped)."""
    seeds: list[int] = []
    for part in text.split(","):
        m = _RANGE.match(part)
        if not m:
            raise TbsimError(f"--seeds {text!r}: expected N, A-B or a comma-separated list of them")
        lo = int(m.group(1))
        hi = int(m.group(2)) if m.group(2) is not None else lo
        if hi < lo:
            raise TbsimError(f"--seeds {text!r}: the range {lo}-{hi} is empty (write the smaller seed first)")
        if lo < -(1 << 63) or hi > (1 << 63) - 1:
            raise TbsimError(f"--seeds {text!r}: a seed is a Java long, from -2**63 to 2**63-1")
        if hi - lo >= 1_000_000:
            raise TbsimError(f"--seeds {text!r}: more than a million seeds in one range")
        seeds.extend(range(lo, hi + 1))
    out, seen = [], set()
    for s in seeds:
        if s not in seen:
            seen.add(s)
            out.append(s)
    return out


# -- teams -------------------------------------------------------------------------------------

def side_of(robot: Any) -> str:
    """West when the robot stands at x < 0 in the file, as SocSmallSim decides."""
    return WEST if robot.x < 0 else EAST


def with_teams(scene: Any, west: str | None = None, east: str | None = None) -> Any:
    """The scene with the control system of every West (East) robot replaced by ``west`` (``east``).

    Robots keep their positions, colours and source positions: errors still point into the file.
    """
    if not west and not east:
        return scene
    from tbsim.dsc import RobotEntity

    wanted = {WEST: west, EAST: east}
    found = {WEST: False, EAST: False}
    entities = []
    for e in scene.entities:
        if isinstance(e, RobotEntity):
            side = side_of(e)
            found[side] = True
            if wanted[side]:
                e = dataclasses.replace(e, control_class=wanted[side])
        entities.append(e)
    for side in (WEST, EAST):
        if wanted[side] and not found[side]:
            raise TbsimError(f"{scene.path}: --{side} {wanted[side]}: the scene has no robot on the "
                             f"{side.capitalize()} side (x {'<' if side == WEST else '>='} 0)")
    return dataclasses.replace(scene, entities=tuple(entities))


def team_names(scene: Any) -> tuple[str, str]:
    """(West team, East team): the control classes on each side, ``+``-joined if mixed."""
    from tbsim.dsc import RobotEntity

    names: dict[str, list[str]] = {WEST: [], EAST: []}
    for e in scene.entities:
        if isinstance(e, RobotEntity):
            side = names[side_of(e)]
            if e.control_class not in side:
                side.append(e.control_class)
    return "+".join(names[WEST]) or "-", "+".join(names[EAST]) or "-"
