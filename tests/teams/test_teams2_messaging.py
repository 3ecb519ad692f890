"""TeamBots' communication semantics, as CommTeam uses them (tbsim.communication).

Facts from TeamBots 2.0e (TransceiverSim, CircularBuffer, CircularBufferEnumeration), checked on
the JVM where noted:

* a unicast is delivered at once into the receiver's 100-slot ring buffer, as a copy; teammate
  slots are numbered so that slot = player number in a 5-robot team;
* broadcast reaches every teammate but the sender; an id above the team size is a
  CommunicationException (CommTeam ignores it), an id equal to it an array-index error;
* a cursor made when the buffer holds more than 100 messages starts at the oldest still held; a
  cursor that falls more than 100 behind reads the overwritten slots in slot order (a Java run of
  CircularBuffer(100) with 150 puts read 100..149, 50..149 from a cursor made before them, and
  50..149 from one made after);
* CommTeam's prints go to logging, never to stdout.
"""

from __future__ import annotations

import pytest

from gamekit import new_game
from teams2kit import COMMTEAM_LOG, recording
from tbsim.communication import BUFFER_SIZE, CommunicationError, ReceiveBuffer, StringMessage


def _west(game, number):  # type: ignore[no-untyped-def]
    return next(r for r in game.robots if not r.east and r.get_player_number() == number)


def test_slots_are_player_numbers_and_unicast_delivers_a_copy_at_once() -> None:
    game = new_game("CommTeam", "SchemaDemo", seed=1)
    sender = _west(game, 3)
    for slot in range(5):
        before = [r.transceiver.buffer.count for r in game.robots]
        message = StringMessage(val="hello")
        sender.unicast(slot, message)
        message.val = "changed after sending"
        after = [r.transceiver.buffer.count for r in game.robots]
        receiver = _west(game, slot)
        assert [a - b for a, b in zip(after, before)] == [int(r is receiver) for r in game.robots]
        got = receiver.transceiver.buffer.slots[before[game.robots.index(receiver)] % BUFFER_SIZE]
        assert got is not message and got.val == "hello"


def test_broadcast_skips_the_sender_and_bad_ids_fail_as_in_java() -> None:
    game = new_game("CommTeam", "SchemaDemo", seed=1)
    sender = _west(game, 3)
    before = [r.transceiver.buffer.count for r in game.robots]
    sender.broadcast(StringMessage(val="all"))
    got = [r.transceiver.buffer.count - b for r, b in zip(game.robots, before)]
    assert got == [int(not r.east and r is not sender) for r in game.robots]
    with pytest.raises(CommunicationError):
        sender.unicast(6, StringMessage())
    with pytest.raises(CommunicationError):
        sender.unicast(-1, StringMessage())
    with pytest.raises(IndexError):
        sender.unicast(5, StringMessage())


def test_ring_buffer_cursors_read_as_javas_circular_buffer_enumeration() -> None:
    buffer = ReceiveBuffer()
    early = buffer.cursor()
    for i in range(150):
        buffer.put(StringMessage(val=str(i)))
    late = buffer.cursor()
    assert [int(m.val) for m in early] == list(range(100, 150)) + list(range(50, 150))
    assert [int(m.val) for m in late] == list(range(50, 150))
    buffer.put(StringMessage(val="150"))
    assert early.has_more_elements() and early.next_element().val == "150"


def test_player_2_reads_player_3s_message_a_step_later_and_logs_it(capsys: pytest.CaptureFixture[str]) -> None:
    game = new_game("CommTeam", "SchemaDemo", seed=1)
    three = _west(game, 3)
    two = _west(game, 2)
    assert game.robots.index(two) < game.robots.index(three)  # player 2 steps first
    sent_at = []
    with recording(COMMTEAM_LOG) as log:
        for _ in range(120):
            count = two.transceiver.buffer.count
            t = three.get_time()
            game.kernel.step()
            if two.transceiver.buffer.count > count:
                sent_at.append(t)
    assert sent_at, "player 3 never had the ball in its kicker in the first 120 steps"
    # Java (seed 1): the first "2 received:" blocks are printed at 300, 3700 and 4800 ms
    assert [t for t, _ in log.records[:3]] == [300, 3700, 4800]
    assert [t for t, _ in log.records] == [t + 50 for t in sent_at]
    assert capsys.readouterr().out == ""
