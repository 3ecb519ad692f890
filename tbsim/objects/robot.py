"""What every simulated robot shares: identity, clock, dictionary, display string, speed, radio.

TeamBots' robot classes all implement ``SimpleInterface`` and (most) ``Transceiver``; the soccer
and forage robots mix this in so the plumbing exists once. A robot keeps ``time`` (its own clock,
ms), ``id``, ``dictionary``, ``display_string``, a :class:`tbsim.communication.Transceiver`
in ``transceiver`` and ``_player_number`` (set when it is bound to the world).
"""

from __future__ import annotations

from tbsim.communication import Message, ReceiveCursor
from tbsim.geometry.vec2 import Vec2


class RobotCommon:
    """Identity, time and communication methods of a simulated robot (mixin)."""

    # -- time and identity -----------------------------------------------------------------
    def get_time(self) -> int:
        """Milliseconds of simulated time since this robot was created (0 in the first step)."""
        return self.time  # type: ignore[attr-defined,no-any-return]

    def get_id(self, t: int = -1) -> int:
        """The unique simulation id (index in the world, file order)."""
        return self.id  # type: ignore[attr-defined,no-any-return]

    def set_id(self, id: int) -> None:
        self.id = id

    def get_player_number(self, t: int = -1) -> int:
        """id % team size (team = robots with this robot's vision class)."""
        return self._player_number  # type: ignore[attr-defined,no-any-return]

    def get_dictionary(self):  # type: ignore[no-untyped-def]
        """The scene's shared ``dictionary`` table (get_string / get_double / get_int)."""
        return self.dictionary  # type: ignore[attr-defined]

    def get_position(self, t: int = -1) -> Vec2:
        """Absolute position (a new vector)."""
        return Vec2(self.x, self.y)  # type: ignore[attr-defined]

    def get_foreground_color(self) -> int:
        return self.fg  # type: ignore[attr-defined,no-any-return]

    def get_background_color(self) -> int:
        return self.bg  # type: ignore[attr-defined,no-any-return]

    def set_display_string(self, s: str) -> None:
        """Text shown next to the robot when view_robot_state is on."""
        self.display_string = s

    def state_text(self) -> str:
        return self.display_string  # type: ignore[no-any-return]

    def quit(self) -> None:
        """Does nothing (as in TeamBots)."""

    # -- speed -------------------------------------------------------------------------------
    def set_speed(self, t: int, speed: float) -> None:
        """Speed as a fraction of the base speed, clipped to [0, 1] (no reverse). NaN is refused
        (ValueError): TeamBots lets it through and the robot leaves the field silently."""
        self.desired_speed = clip_speed(speed)

    def set_base_speed(self, speed: float) -> None:
        """Base speed in m/s, clipped to [0, the robot's MAX_TRANSLATION]."""
        top = self.MAX_TRANSLATION  # type: ignore[attr-defined]
        if speed > top:
            speed = top
        elif speed < 0.0:
            speed = 0.0
        self.base_speed = speed

    # -- communication ---------------------------------------------------------------------
    def broadcast(self, message: Message) -> None:
        """Send a copy to every teammate (not to yourself). Immediate, unlimited range."""
        self.transceiver.broadcast(message)  # type: ignore[attr-defined]

    def unicast(self, id: int, message: Message) -> None:
        """Send a copy to the teammate in slot ``id`` (its player number)."""
        self.transceiver.unicast(id, message)  # type: ignore[attr-defined]

    def multicast(self, ids: list[int], message: Message) -> None:
        """Send a copy to each slot in ``ids``."""
        self.transceiver.multicast(ids, message)  # type: ignore[attr-defined]

    def get_receive_channel(self) -> ReceiveCursor:
        """A new cursor over received messages, starting at the oldest still buffered."""
        return self.transceiver.buffer.cursor()  # type: ignore[attr-defined,no-any-return]

    def set_communication_max_range(self, r: float) -> None:
        """Stored, never applied (as in TeamBots)."""
        self.transceiver.max_range = r  # type: ignore[attr-defined]

    def connected(self) -> bool:
        return True

    def receive(self, message: Message) -> None:
        self.transceiver.receive(message)  # type: ignore[attr-defined]


def clip_speed(speed: float) -> float:
    """``set_speed``'s rule: clipped to [0, 1]; NaN refused (ValueError)."""
    if speed > 1.0:
        return 1.0
    if speed < 0.0:
        return 0.0
    if speed != speed:
        raise ValueError("speed NaN: a robot cannot move at a speed that is not a number")
    return speed
