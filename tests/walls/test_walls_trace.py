"""walls.dsc (the Walls domain's SchemaDemo) against a TeamBots 2.0e trace (data/README.md).

The robot's position, body and turret heading every 10 steps must equal the Java run's bit for
bit. The noise schema's first timer and heading come from Java's unseeded ``Math.random()``: the
trace harness seeded it (``-Dmathseed=31``) and the replay seeds tbsim's stand-in the same, so the
whole course is compared.
"""

from __future__ import annotations

import logging
from pathlib import Path

from tbsim.controllers.walls.schemademo import SchemaDemo
from trace_kit import replay

DATA = Path(__file__).parent / "data"


def test_schemademo_follows_the_teambots_trace_exactly(monkeypatch):
    assert replay(DATA / "Walls" / "walls.dsc", DATA / "walls.trace", monkeypatch, 31) == []


def test_the_copy_test_lines_go_to_the_log(monkeypatch, caplog):
    caplog.set_level(logging.INFO, logger="tbsim.controllers.walls")
    replay(DATA / "Walls" / "walls.dsc", DATA / "walls.trace", monkeypatch, 31)
    java = [line.split(" ", 3)[3] for line in (DATA / "walls.trace").read_text().splitlines()
            if line.startswith("G ") and ("before" in line or "after" in line)]
    assert java == ["before 0.0", "after  0.0", "after  1.0"]
    assert [r.getMessage() for r in caplog.records if r.name == "tbsim.controllers.walls"] == java


def test_the_stock_file_loads_the_walls_class_not_the_soccer_team():
    from tbsim import dsc
    from tbsim.kernel import Kernel

    k = Kernel(dsc.load(str(DATA / "Walls" / "walls.dsc")), timeout=100)
    k.start_trial()
    assert type(k.world.controllers[0]) is SchemaDemo
