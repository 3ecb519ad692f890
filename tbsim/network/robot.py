"""``EDU.cmu.cs.coral.abstractrobot.NetNodeSim``: a network node that only talks.

A NetNodeSim is a robot (a control system drives it, it has an id, a player number, a clock and
TeamBots' radio) with no body in the physics: it never moves, is no obstacle, cannot be pushed or
picked up, senses nothing (obstacles, vision, teammates and opponents are always empty) and
ignores steering and speed commands. Its closest point is the centre-minus-0.5 m of a disc.

Messages go to teammates (robots of the same vision class) by slot, as TeamBots'
``TransceiverSim`` sends them: immediately, to every range. tbsim counts what each node sends and
receives for the trial report (tbsim addition; TeamBots counted nothing). Drawn as a filled disc
of radius 0.5 m; the state view shows the display string, but not TeamBots' display vector (10 m
straight up, reset every step).
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

from tbsim.communication import Message, Transceiver
from tbsim.geometry.vec2 import Vec2
from tbsim.objects.base import CircularBody, SimulatedObject
from tbsim.objects.robot import RobotCommon

if TYPE_CHECKING:
    from tbsim.kernel.world import World

RADIUS = 0.5


class NetNodeSim(RobotCommon, CircularBody, SimulatedObject):
    """A motionless network node (``EDU.cmu.cs.coral.abstractrobot.NetNodeSim``)."""

    #: reads no dictionary / --set option (see tbsim.plugins.options)
    declared_options = ()

    is_robot = True
    has_dynamics = True
    robot_kind = "NetNode"
    robot_kinds: tuple[str, ...] = ("NetNode",)
    java_name = "EDU.cmu.cs.coral.abstractrobot.NetNodeSim"

    RADIUS = RADIUS
    MAX_TRANSLATION = 0.0

    def __init__(self) -> None:
        super().__init__()
        self.radius = RADIUS  # an instance field: a class attribute would hide the typed one
        self.time = 0
        self.timed = 0.0
        self.transceiver = Transceiver(self)
        self.dictionary = None
        self.display_string = "blank"
        self.obstacle_range = 1.0
        self.kin_range = 4.0
        self.desired_speed = 0.0
        self.base_speed = 0.0
        self.sent = 0
        self._player_number = 0
        self._world_objects: list[Any] = []

    def init(self, x, y, theta, radius, fg, bg, vision_class, id, seed):  # type: ignore[no-untyped-def]
        """The loader's ``init``: theta and r are ignored (the node is a 0.5 m disc)."""
        super().init(x, y, theta, RADIUS, fg, bg, vision_class, id, seed)
        self.time = 0
        self.timed = 0.0
        self.transceiver = Transceiver(self)
        self.sent = 0

    def bind(self, world: "World") -> None:
        """Join the radio team (robots of this vision class) and learn the player number."""
        team = [o for o in world.objects if o.is_robot and o.vision_class == self.vision_class]
        self.transceiver.bind_team(team, team[0].id if team else 0)
        self._player_number = self.id % len(team) if team else 0
        self._world_objects = world.objects

    def step(self, dt_ms: int, world: "World") -> None:
        self.time += dt_ms
        self.timed = self.timed + dt_ms / 1000.0

    # -- the SimpleInterface, all inert ------------------------------------------------------
    def get_obstacles(self, t: int) -> list[Vec2]:
        return []

    def set_obstacle_max_range(self, r: float) -> None:
        self.obstacle_range = r

    def get_visual_objects(self, t: int, channel: int) -> list[Vec2]:
        return []

    def get_visual_sizes(self, t: int, channel: int) -> list[float]:
        return []

    def get_teammates(self, t: int) -> list[Vec2]:
        return []

    def get_opponents(self, t: int) -> list[Vec2]:
        return []

    def set_kin_max_range(self, r: float) -> None:
        self.kin_range = r

    def get_steer_heading(self, t: int = -1) -> float:
        return 0.0

    def set_steer_heading(self, t: int, heading: float) -> None:
        """Ignored: a node does not move."""

    def reset_steer_heading(self, heading: float) -> None:
        """Ignored."""

    def set_speed(self, t: int, speed: float) -> None:
        """Ignored."""

    def set_base_speed(self, speed: float) -> None:
        """Ignored."""

    def reset_position(self, p: Vec2) -> None:
        self.x = p.x
        self.y = p.y

    # -- radio, counted ----------------------------------------------------------------------
    def unicast(self, id: int, message: Message) -> None:
        """Send a copy to the teammate in slot ``id`` (counted when it is delivered)."""
        self.transceiver.unicast(id, message)
        self.sent += 1

    def broadcast(self, message: Message) -> None:
        """Send a copy to every teammate but this node."""
        self.transceiver.broadcast(message)
        self.sent += sum(1 for r in self.transceiver.team if r is not self)

    def multicast(self, ids: list[int], message: Message) -> None:
        for i in ids:
            self.unicast(i, message)

    @property
    def received(self) -> int:
        """Messages received so far this trial."""
        return self.transceiver.buffer.count

    # -- report and drawing ------------------------------------------------------------------
    def report(self) -> dict[str, Any]:
        """The world's network traffic, reported once, by its first node."""
        nodes = [o for o in self._world_objects if isinstance(o, NetNodeSim)]
        if not nodes or nodes[0] is not self:
            return {}
        return {"network": {
            "nodes": [{"id": n.id, "player": n._player_number, "sent": n.sent,
                       "received": n.received} for n in nodes],
            "sent": sum(n.sent for n in nodes),
            "received": sum(n.received for n in nodes),
        }}

    def draw(self, canvas) -> None:  # type: ignore[no-untyped-def]
        """A filled disc of 0.5 m in the foreground colour, as TeamBots draws it."""
        canvas.circle(self.x, self.y, RADIUS, self.fg, self.fg)

    @property
    def num(self) -> int:
        return self._player_number
