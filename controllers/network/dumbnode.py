"""``DumbNodeGen`` and ``DumbNode``: TeamBots' network demo nodes.

``DumbNodeGen`` knows a fixed topology by player number: node 0 forwards to 1 with probability 0.9
and to 2 with 0.1, node 1 to 2 (0.9) or 0 (0.1), node 2 to 0 (0.9) or 1 (0.1). At configure,
node 0 unicasts one ``StringMessage`` ("I am the message") to node 2. Every step a node shows " ",
then for each message waiting on its receive channel shows "#" and forwards it to the neighbour
drawn with its own ``Random(seed)`` (``next_double()`` minus the probabilities in order, the first
to reach ≤ 0). Delivery is immediate and nodes step in file order, so a message can make several
hops in one step. A node with another player number has no neighbours: forwarding then fails as
in Java (an index error stops the run). It also logs the dictionary's ``topology`` entry, which
it never reads.
"""

from __future__ import annotations

import logging

from tbsim.communication import CommunicationError, StringMessage
from tbsim.jrandom import JavaRandom
from tbsim.kernel.control import OK
from tbsim.network.control import ControlSystemNetNode
from tbsim.plugins.options import Option

log = logging.getLogger("tbsim.controllers.network")

#: player number -> ((neighbour, probability), ...), in the order the draw tests them
TOPOLOGY = {
    0: ((1, 0.9), (2, 0.1)),
    1: ((2, 0.9), (0, 0.1)),
    2: ((0, 0.9), (1, 0.1)),
}


class DumbNodeGen(ControlSystemNetNode):
    """Forwards every message it receives to a random neighbour; node 0 sends the first one."""

    java_name = "DumbNodeGen"
    #: ``topology`` is only logged (from the dictionary; ``--set`` does not reach it)
    declared_options = (Option("topology", "text", None, "logged at configure, never used"),)

    def configure(self) -> None:
        robot = self.robot
        self.rando = JavaRandom(self.seed)
        self.mynum = robot.get_player_number(-1)
        links = TOPOLOGY.get(self.mynum, ((0, 0.0), (0, 0.0)))
        self.connected_to = [n for n, _ in links]
        self.distribution = [p for _, p in links]
        if self.mynum == 0:
            try:
                robot.unicast(2, StringMessage(val="I am the message"))
            except CommunicationError:
                pass
        self.messagesin = robot.get_receive_channel()
        log.info("topology in %s", robot.get_dictionary().get_string("topology"))

    def step(self) -> int:
        robot = self.robot
        robot.set_display_string(" ")
        messages = self.messagesin
        while messages.has_more_elements():
            robot.set_display_string("#")
            received = messages.next_element()
            send = self.rando.next_double()
            i = 0
            while i < len(self.connected_to):
                send -= self.distribution[i]
                if send <= 0:
                    break
                i += 1
            to = self.connected_to[i]  # i == 2 fails, as Java's array access does
            try:
                robot.unicast(to, received)
            except CommunicationError:
                pass
        return OK

    def trial_start(self) -> None:
        log.info("trialInit()")

    def trial_end(self) -> None:
        log.info("trialEnd()")


class DumbNode(ControlSystemNetNode):
    """A node that does nothing."""

    java_name = "DumbNode"
    declared_options = ()

    def trial_start(self) -> None:
        log.info("trialInit()")

    def trial_end(self) -> None:
        log.info("trialEnd()")
