"""CommTeam: BasicTeam's play plus TeamBots' communication demonstration.

The Java team moves exactly as BasicTeam does (same roles, spots and kicks), so the movement is
BasicTeam's step. On top of it: every robot takes one receive cursor at configure time and, each
step, reads every message that has arrived since; player 3, whenever the ball is in its kicker,
unicasts a ``StringMessage`` "3 can kick" to teammate slot 2. The messages never change play.

Delivery follows TeamBots' transceiver (:mod:`tbsim.communication`): a unicast lands in the
receiver's ring buffer at once, so a message sent in step k is read by player 2 in step k when
player 2 steps later than player 3, else in step k + 1 (in the stock layout player 2 steps first,
so k + 1). What Java prints on receipt (``"2 received:"`` and the message's ``paramString``) goes
to this module's logger at INFO, one record per message.

Deterministic: no randomness, no clock; games are compared with Java's goal timelines.
"""

from __future__ import annotations

import logging

from tbsim.communication import CommunicationError, StringMessage
from tbsim.controllers.soccer.basicteam import BasicTeam

log = logging.getLogger(__name__)

#: The player that announces it can kick, and the teammate slot it tells.
SENDER = 3
RECEIVER = 2


def message_text(message: StringMessage) -> str:
    """Java's ``StringMessage.toString()``: ``sender: N\\nval: V\\n``."""
    return f"sender: {message.sender}\nval: {message.val}\n"


class CommTeam(BasicTeam):
    """TeamBots' CommTeam: BasicTeam's roles, and player 3 tells player 2 when it can kick."""

    def configure(self) -> None:
        self.messages_in = self.robot.get_receive_channel()

    def step(self) -> int:
        status = super().step()
        robot = self.robot
        ts = robot.get_time()
        me = robot.get_player_number(ts)
        if robot.can_kick(ts) and me == SENDER:
            try:
                robot.unicast(RECEIVER, StringMessage(val=f"{me} can kick"))
            except CommunicationError:
                pass  # a team of one or two: Java catches and ignores it too
        inbox = self.messages_in
        while inbox.has_more_elements():
            received = inbox.next_element()
            log.info("%d received:\n%s", me, message_text(received), extra={"sim_time_ms": ts})
        return status
