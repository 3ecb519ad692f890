"""``Domains/CTF/basic.dsc`` against TeamBots 2.0e, step for step (data/README.md).

The Java run had ``Math.random()`` reseeded with ``setSeed(1)`` (its only unseeded input: the
six noise nodes' first timer and heading). tbsim's stand-in for it is one stream per run, shared
by all robots, so giving the run ``java.util.Random(1)`` there makes the *whole* game
deterministic on both sides: every robot's position, steering and turret heading and what it
holds, every moved flag's position and every display string at 130 snapshots (every 50 steps,
6500 steps), and every pick-up, put-down and reward of the whole 15 001-step game with its step,
are compared exactly. One full game is played (module fixture).
"""

from __future__ import annotations

import logging
from pathlib import Path

import pytest

from tbsim import dsc
from tbsim.ctf.control import MATH_OWNER
from tbsim.jrandom import JavaRandom
from tbsim.kernel import Kernel

DATA = Path(__file__).parent / "data"
SNAPSHOT_STEPS, EVERY = 6500, 50


def _java_trace():
    snaps: dict[int, list[tuple]] = {}
    cur: list[tuple] = []
    for line in (DATA / "basic_mathseed1.trace").read_text().splitlines():
        kind, _, rest = line.partition(" ")
        if kind == "S":
            cur = snaps.setdefault(int(rest.split()[0]), [])
        elif kind == "O":
            p = rest.split(" ")
            cur.append(("O", int(p[0]), p[1], *map(float, p[2:])))
        elif kind in ("M", "D"):
            ident, _, text = rest.partition(" ")
            cur.append((kind, int(ident), int(text) if kind == "M" else text))
    return snaps


def _java_game():
    """The whole game's printed lines (step index, t_ms, text; loading excluded) and its end."""
    events: list[tuple[int, int, str]] = []
    end = None
    for line in (DATA / "basic_mathseed1_events.txt").read_text().splitlines():
        kind, _, rest = line.partition(" ")
        if kind == "G":
            step, t, text = rest.split(" ", 2)
            if int(step) > 0:
                events.append((int(step), int(t), text))
        elif kind == "END":
            end = tuple(map(int, rest.split()))
    return events, end


def _snapshot(world, moved: dict[int, tuple[float, float]]) -> list[tuple]:
    out: list[tuple] = []
    for o in world.objects:
        if o.is_robot:
            held = o.in_gripper.id if o.in_gripper is not None else -1
            out.append(("O", o.id, o.java_name, o.x, o.y, o.st, o.turret, float(held)))
            out.append(("M", o.id, o.transceiver.buffer.count))
            out.append(("D", o.id, o.display_string))
        elif moved.get(o.id) != (o.x, o.y):
            moved[o.id] = (o.x, o.y)
            out.append(("O", o.id, o.java_name, o.x, o.y))
    return out


class _Events(logging.Handler):
    def __init__(self) -> None:
        super().__init__(logging.INFO)
        self.step = 0
        self.seen: list[tuple[int, str]] = []

    def emit(self, record: logging.LogRecord) -> None:
        self.seen.append((self.step, record.getMessage()))


@pytest.fixture(scope="module")
def tbsim_run():
    kernel = Kernel(dsc.load(str(DATA / "basic.dsc")), math="exact")
    kernel.context.shared_state(MATH_OWNER)["random"] = JavaRandom(1)
    handler = _Events()
    loggers = [logging.getLogger(n) for n in ("tbsim.objects", "tbsim.controllers.ctf")]
    levels = [lg.level for lg in loggers]
    for lg in loggers:
        lg.addHandler(handler)
        lg.setLevel(logging.INFO)
    try:
        kernel.start_trial()
        snaps: dict[int, list[tuple]] = {}
        moved: dict[int, tuple[float, float]] = {}
        step = 0
        ended = False
        while not ended:
            handler.step = step
            ended = kernel.step()
            step += 1
            if step % EVERY == 0 and step <= SNAPSHOT_STEPS:
                snaps[step] = _snapshot(kernel.world, moved)
    finally:
        for lg, level in zip(loggers, levels):
            lg.removeHandler(handler)
            lg.setLevel(level)
    end = (kernel.steps, kernel.sim_time)
    result = kernel.end_trial()
    return snaps, [e for e in handler.seen if e[0] > 0], result.report, end


def test_every_snapshot_matches_java(tbsim_run):
    java = _java_trace()
    snaps, _, _, _ = tbsim_run
    assert sorted(java) == sorted(snaps)
    for step in sorted(java):
        assert snaps[step] == java[step], f"first difference after step {step}"


def test_every_pick_up_put_down_and_reward_of_the_game_matches_java(tbsim_run):
    java, end = _java_game()
    _, events, _, tbsim_end = tbsim_run
    assert len(java) == 60
    assert events == [(step, text) for step, _, text in java]
    assert tbsim_end == end == (15001, 3000000)


def test_the_report_counts_java_s_rewards(tbsim_run):
    java, _ = _java_game()
    _, _, report, _ = tbsim_run
    ctf = report["ctf"]
    rewards = [(t, int(text.rsplit(" ", 1)[1])) for _, t, text in java if text.startswith("Reward")]
    assert [(r["t_ms"], r["player"]) for r in ctf["rewards"]] == rewards
    red, blue = ctf["teams"]
    assert (red["vision_class"], red["controls"]) == (2, ["capturered"] * 3)
    assert (blue["vision_class"], blue["controls"]) == (5, ["captureblue", "harrassblue", "captureblue"])
    assert red["rewards"] + blue["rewards"] == len(rewards) == 20
    picks = sum(1 for _, _, text in java if text == "picked up")
    drops = sum(1 for _, _, text in java if text == "put down")
    assert red["picked_up"] + blue["picked_up"] == picks
    assert red["put_down"] + blue["put_down"] == drops
    assert sum(ctf["flags_in_play"].values()) == 20 - drops - (picks - drops)
