"""What a forage world can tell about its trial: pick-ups and put-downs (forage spec §3.2).

TeamBots measures nothing in a forage world: its attractors only print ``picked up`` and
``put down``. tbsim records those moments instead (deliberate addition, spec §3.2 [port]) in one
:class:`ForageLedger` per world, shared by every pickupable object, and reports per trial:

* ``picked_up`` / ``put_down``: counts by object class (the Java class's short name);
* ``delivered``: put-downs after which the object left play (its vision class became −1: any
  ``AttractorSim`` put-down, an ``AttractorPermSim`` put-down within 1 m of the origin);
* ``remaining``: pickupable objects still visible (class ≥ 0) and not held, by class;
* ``events``: every pick-up and put-down in order, with the kernel time, robot id, object id,
  class and position.
"""

from __future__ import annotations

from typing import Any

_ATTR = "forage_ledger"


class ForageLedger:
    """The event log of one trial's world."""

    def __init__(self) -> None:
        self.events: list[dict[str, Any]] = []
        self.members: list[Any] = []
        self.world: Any = None

    @classmethod
    def of(cls, world: Any, member: Any) -> tuple["ForageLedger", bool]:
        """The world's ledger (created on first use) and whether ``member`` is its first member."""
        ledger = getattr(world, _ATTR, None)
        first = ledger is None
        if first:
            ledger = cls()
            ledger.world = world
            setattr(world, _ATTR, ledger)
        ledger.members.append(member)
        return ledger, first

    def _time(self) -> int:
        return int(getattr(self.world, "sim_time", 0))

    def record(self, event: str, obj: Any, holder: Any, x: float, y: float, retired: bool = False) -> None:
        """Note a ``pick_up`` or ``put_down`` of ``obj`` by ``holder`` at (x, y)."""
        entry: dict[str, Any] = {
            "t_ms": self._time(),
            "event": event,
            "robot": getattr(holder, "id", None),
            "object": obj.id,
            "class": short_name(obj),
            "x": x,
            "y": y,
        }
        if event == "put_down":
            entry["delivered"] = retired
        self.events.append(entry)

    def report(self) -> dict[str, Any]:
        picked: dict[str, int] = {}
        dropped: dict[str, int] = {}
        delivered: dict[str, int] = {}
        for e in self.events:
            name = e["class"]
            if e["event"] == "pick_up":
                picked[name] = picked.get(name, 0) + 1
            else:
                dropped[name] = dropped.get(name, 0) + 1
                if e.get("delivered"):
                    delivered[name] = delivered.get(name, 0) + 1
        remaining: dict[str, int] = {}
        for m in self.members:
            if m.is_pickupable and m.vision_class >= 0 and not m.picked_up:
                name = short_name(m)
                remaining[name] = remaining.get(name, 0) + 1
        return {
            "picked_up": picked,
            "put_down": dropped,
            "delivered": delivered,
            "remaining": remaining,
            "events": list(self.events),
        }


def short_name(obj: Any) -> str:
    """The Java class's short name of a simulated object (``AttractorSim``)."""
    return str(getattr(obj, "java_name", type(obj).__name__)).rsplit(".", 1)[-1]
