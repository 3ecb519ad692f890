"""Replaying a Java Cye trace in tbsim: parse it, give tbsim Java's unseeded draws, compare.

Trace lines (data/README.md): ``G 0 0 position x y`` (each Cye ball's random place, printed by
the ball at creation, in file order); ``R ball|noise|points|rand ...`` (the state after loading
of what Java drew from unseeded generators); every K steps ``S <step> <t>``, then ``C <id> x y
heading tx ty trailer_heading`` per Cye and ``B <id> x y vx vy`` per ball; ``END <steps> <t>``.

tbsim draws those values from its run context; the replay replaces them with Java's, at the
moment Java drew them: the balls' places and headings when they are bound (before the load-time
zero step, whose collision tests depend on where the balls are), the team's way points, noise
and generator after configuration. Everything else is deterministic and compared bit for bit.
"""

from __future__ import annotations

import contextlib
from collections.abc import Iterator
from pathlib import Path
from typing import Any

from tbsim import dsc
from tbsim.cye.ball import CyeBallSim
from tbsim.geometry.vec2 import Vec2
from tbsim.jrandom import JavaRandom
from tbsim.kernel import Kernel

DATA = Path(__file__).parent / "data"
_MULT = 0x5DEECE66D


def read_trace(name: str) -> dict[str, Any]:
    """{"places": [(x, y)], "draws": [[kind, ...]], "frames": {step: {id: values}}, "end": ...}"""
    places: list[tuple[float, float]] = []
    draws: list[list[str]] = []
    frames: dict[int, dict[int, tuple[float, ...]]] = {}
    cur: dict[int, tuple[float, ...]] | None = None
    end = None
    for line in (DATA / name).read_text().splitlines():
        f = line.split()
        if not f:
            continue
        if f[0] == "G" and len(f) == 6 and f[3] == "position":
            places.append((float(f[4]), float(f[5])))
        elif f[0] == "R":
            draws.append(f[1:])
        elif f[0] == "S":
            cur = frames.setdefault(int(f[1]), {})
        elif f[0] in ("C", "B") and cur is not None:
            cur[int(f[1])] = tuple(float(v) for v in f[2:])
        elif f[0] == "END":
            end = (int(f[1]), int(f[2]))
    return {"places": places, "draws": draws, "frames": frames, "end": end}


def random_in_state(state: int) -> JavaRandom:
    """A JavaRandom whose internal 48-bit state is ``state``."""
    rnd = JavaRandom(0)
    rnd.set_seed(state ^ _MULT)  # set_seed scrambles with the multiplier: undo it
    return rnd


@contextlib.contextmanager
def java_ball_draws(trace: dict[str, Any]) -> Iterator[None]:
    """While active, Cye balls take Java's place and heading when bound (in file order)."""
    places = list(trace["places"])
    headings = [d for d in trace["draws"] if d[0] == "ball"]
    original = CyeBallSim.bind

    def bind(self: CyeBallSim, world: Any) -> None:
        original(self, world)
        k = sum(1 for o in world.objects[: self.id] if isinstance(o, CyeBallSim))
        x, y = places[k]
        d = headings[k]
        self.place(Vec2(x, y))
        self.vel = Vec2.raw(float(d[3]), float(d[4]), float(d[5]), float(d[6]))

    CyeBallSim.bind = bind  # type: ignore[method-assign]
    try:
        yield
    finally:
        CyeBallSim.bind = original  # type: ignore[method-assign]


def after_loading(kernel: Kernel, trace: dict[str, Any]) -> list[str]:
    """Give the teams Java's draws; list where tbsim's loaded balls differ from Java's."""
    world = kernel.world
    controllers = {c.robot.id: c for c in world.controllers}
    problems = []
    for kind, *d in trace["draws"]:
        if kind == "ball":
            ball = world.objects[int(d[0])]
            want = (float(d[1]), float(d[2]), float(d[3]), float(d[4]), int(d[7]))
            got = (ball.x, ball.y, ball.vel.x, ball.vel.y, ball.rando._seed)
            if got != want:
                problems.append(f"ball {d[0]} after loading: tbsim {got} != java {want}")
        elif kind == "noise":
            ctl = controllers[int(d[0])]
            ctl.noise.accum = float(d[1])
            ctl.noise.last = Vec2.raw(float(d[2]), float(d[3]), float(d[4]), float(d[5]))
        elif kind == "points":
            ctl = controllers[int(d[0])]
            ctl.wander_point.point = Vec2(float(d[1]), float(d[2]))
            ctl.way_point.point = Vec2(float(d[3]), float(d[4]))
        elif kind == "rand":
            controllers[int(d[0])].random = random_in_state(int(d[1]))
    return problems


def state(obj: Any) -> tuple[float, ...]:
    """What the trace records for a Cye or a ball."""
    if hasattr(obj, "trailer_steer"):
        return (obj.x, obj.y, obj.steer.t, obj.tx, obj.ty, obj.trailer_steer.t)
    return (obj.x, obj.y, obj.vel.x, obj.vel.y)


def replay(dsc_path: str | Path, trace: dict[str, Any], steps: int) -> tuple[list[str], Kernel]:
    """Run ``steps`` steps with Java's draws; the mismatches (at most a few) and the kernel."""
    kernel = Kernel(dsc.load(str(dsc_path)), math="exact", timeout=10**9)
    with java_ball_draws(trace):
        kernel.start_trial()
    problems = after_loading(kernel, trace)
    frames = trace["frames"]
    for step in range(1, steps + 1):
        kernel.step()
        for oid, expected in frames.get(step, {}).items():
            got = state(kernel.world.objects[oid])
            if got != expected:
                problems.append(f"step {step} object {oid}: tbsim {got} != java {expected}")
        if len(problems) > 5:
            break
    return problems, kernel
