"""Robot communication: TeamBots' ``Transceiver`` and message classes (spec §5.12).

Delivery is immediate and unlimited in range; each recipient gets a shallow copy; every robot has a
100-message ring buffer, and ``get_receive_channel()`` returns a *new* cursor starting at the
oldest message still held (calling it every step re-reads old messages, as in the original).
"""

from __future__ import annotations

import copy
from dataclasses import dataclass, field

BUFFER_SIZE = 100
BROADCAST, MULTICAST, UNICAST = 0, 1, 2


class CommunicationError(Exception):
    """TeamBots' CommunicationException (e.g. an illegal receiver id)."""


@dataclass
class Message:
    type: int = BROADCAST
    sender: int = 0
    receivers: list[int] = field(default_factory=list)


@dataclass
class StringMessage(Message):
    val: str = "empty"


@dataclass
class LongMessage(Message):
    val: int = 0


@dataclass
class PositionMessage(Message):
    val: object = None


@dataclass
class RegisterMessage(Message):
    val: int = 0


@dataclass
class ReinforcementMessage(Message):
    val: float = 0.0


@dataclass
class AckMessage(Message):
    pass


@dataclass
class TerminateMessage(Message):
    pass


class ReceiveBuffer:
    """A ring buffer of the last 100 messages a robot received."""

    __slots__ = ("slots", "count")

    def __init__(self) -> None:
        self.slots: list[Message | None] = [None] * BUFFER_SIZE
        self.count = 0

    def put(self, message: Message) -> None:
        self.slots[self.count % BUFFER_SIZE] = message
        self.count += 1

    def cursor(self) -> "ReceiveCursor":
        return ReceiveCursor(self)


class ReceiveCursor:
    """An enumeration over a receive buffer (``has_more_elements`` / ``next_element``)."""

    __slots__ = ("buffer", "read")

    def __init__(self, buffer: ReceiveBuffer) -> None:
        self.buffer = buffer
        self.read = max(0, buffer.count - BUFFER_SIZE)

    def has_more_elements(self) -> bool:
        return self.buffer.count > self.read

    def next_element(self) -> Message:
        if self.read >= self.buffer.count:
            raise StopIteration("no more messages")
        message = self.buffer.slots[self.read % BUFFER_SIZE]
        self.read += 1
        assert message is not None
        return message

    # Python iteration over what has arrived so far.
    def __iter__(self) -> "ReceiveCursor":
        return self

    def __next__(self) -> Message:
        if not self.has_more_elements():
            raise StopIteration
        return self.next_element()

    hasMoreElements = has_more_elements
    nextElement = next_element


class Transceiver:
    """One robot's radio: sends to its team by slot index (slot = player number for 5-robot teams)."""

    def __init__(self, owner: object) -> None:
        self.owner = owner
        self.buffer = ReceiveBuffer()
        self.team: list = []  # robots by slot
        self.max_range = 4.0

    def bind_team(self, team_in_file_order: list, first_id: int) -> None:
        n = len(team_in_file_order)
        slots: list = [None] * n
        for j, robot in enumerate(team_in_file_order):
            slots[(j + first_id) % n] = robot
        self.team = slots

    def receive(self, message: Message) -> None:
        self.buffer.put(message)

    def unicast(self, id: int, message: Message) -> None:
        n = len(self.team)
        if id < 0 or id > n:  # [quirk] should be id >= n; id == n fails below instead
            raise CommunicationError(f"illegal receiver ID: {id}")
        if id == n:
            raise IndexError(f"Array index out of range: {id}")
        self.team[id].transceiver.receive(copy.copy(message))

    def broadcast(self, message: Message) -> None:
        for slot, robot in enumerate(self.team):
            if robot is not self.owner:
                self.unicast(slot, message)

    def multicast(self, ids: list[int], message: Message) -> None:
        for i in ids:
            self.unicast(i, message)
