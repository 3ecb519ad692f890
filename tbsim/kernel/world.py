"""The world of one trial: objects in file order, control systems, the shared dictionary."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any


class TBDictionary(dict):
    """The .dsc ``dictionary`` table all robots share (TeamBots' ``TBDictionary``)."""

    def get_string(self, key: str) -> str | None:
        return self.get(key)

    def get_double(self, key: str) -> float:
        if key not in self:
            raise KeyError(f'key "{key}" is not in this TBDictionary!')
        return float(self[key])

    def get_int(self, key: str) -> int:
        return int(self.get_double(key))

    getString = get_string
    getDouble = get_double
    getInt = get_int


@dataclass
class World:
    """Everything one trial steps. ``objects[i].id == i``; control systems in robot-line order."""

    objects: list[Any] = field(default_factory=list)
    controllers: list[Any] = field(default_factory=list)
    robots: list[Any] = field(default_factory=list)
    #: objects whose ``step`` does something (static objects are skipped by the kernel)
    movers: list[Any] = field(default_factory=list)
    dictionary: TBDictionary = field(default_factory=TBDictionary)
    #: the soccer ball / referee (the first object of vision class 3), set by the soccer plugin's
    #: tbsim_world_built hook; None in worlds of other domains
    ball: Any = None
    #: kernel time (ms) of the step being run
    sim_time: int = 0
    bounds: tuple[float, float, float, float] = (-5.0, 5.0, -5.0, 5.0)
    #: the string options every control system sees: the scene's dictionary plus --set values
    options: dict[str, str] = field(default_factory=dict)
    #: the run's RunContext (math mode, learners, shared static state, seeded streams)
    context: Any = None
