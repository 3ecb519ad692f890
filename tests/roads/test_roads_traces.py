"""roads.dsc and kuwait.dsc against TeamBots 2.0e traces (tests/roads/data/README.md).

Every van's position and body heading, every 10 (roads) or 20 (kuwait) steps, must equal the
Java run's bit for bit; kuwait's trace also holds the five people (pushable attractors), and
vanpush (tbsim's own scene) the pushed attractor and person. The
vans' noise schema draws its start from Java's unseeded ``Math.random()``, but with gain 0 it
cannot change the course, so the whole trace is deterministic whatever tbsim draws.
"""

from __future__ import annotations

import logging
from pathlib import Path

import pytest

from trace_kit import read_trace, replay

DATA = Path(__file__).parent / "data"


@pytest.mark.parametrize("name", ["roads", "kuwait", "vanpush"])
def test_vans_follow_the_teambots_trace_exactly(name):
    assert replay(DATA / "Roads" / f"{name}.dsc", DATA / f"{name}.trace") == []


def test_the_trace_covers_roads_terrain_and_waypoint_rounds():
    """What the traces exercise (facts of the Java runs, so the replay above means something)."""
    _, roads = read_trace(DATA / "roads.trace")
    last = roads[max(roads)]
    assert roads[10][7] != roads[100][7] == last[7]  # van 7 stopped for good on impassable terrain
    assert last[6][0] > 500 and last[8][0] > 500  # the others drove east, past the road's end
    _, kuwait = read_trace(DATA / "kuwait.trace")
    headings = {round(f[53][2], 1) for f in kuwait.values()}
    assert len(headings) > 3  # gorescue2 turned for several waypoints
    _, push = read_trace(DATA / "vanpush.trace")
    first, last = push[min(push)], push[max(push)]
    assert first[0] != last[0] and first[1] != last[1]  # both people were pushed
    assert last[5][0] == push[100][5][0] > 90  # van 5 stopped on the impassable strip at x = 95
    assert first[6][2] != last[6][2]  # van 6 swirled round the obstacle (and got stuck on it)


def test_console_lines_go_to_the_log_in_teambots_order(caplog):
    caplog.set_level(logging.INFO, logger="tbsim.controllers.roads")
    replay(DATA / "Roads" / "roads.dsc", DATA / "roads.trace")
    java = [line.split(" ", 3)[3] for line in (DATA / "roads.trace").read_text().splitlines()
            if line.startswith("G ") and ("goeast" in line or "trialInit" in line)]
    assert [r.getMessage() for r in caplog.records if r.name == "tbsim.controllers.roads"] == java
