"""Replay a stock scene in tbsim and compare it with a TeamBots trace (see tests/*/data/README.md).

A trace lists, every K steps, ``S <steps run> <t>`` and then ``O <id> <class> <x> <y> [<steer>
[<turret>]]`` for each robot (and attractor); numbers are Java's ``Double.toString``, which
round-trips, so they are compared as exact doubles.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from tbsim import dsc
from tbsim.jrandom import JavaRandom
from tbsim.kernel import Kernel
from tbsim.kernel.context import RunContext


def read_trace(path: Path) -> tuple[int, dict[int, dict[int, tuple[float, ...]]]]:
    """(steps run, {step: {object id: (x, y, headings...)}}) of a trace file."""
    frames: dict[int, dict[int, tuple[float, ...]]] = {}
    current: dict[int, tuple[float, ...]] = {}
    end = -1
    for line in path.read_text().splitlines():
        kind, _, rest = line.partition(" ")
        if kind == "S":
            current = frames.setdefault(int(rest.split()[0]), {})
        elif kind == "O":
            fields = rest.split()
            current[int(fields[0])] = tuple(float(v) for v in fields[2:])
        elif kind == "END":
            end = int(rest.split()[0])
    return end, frames


def state_of(obj: Any) -> tuple[float, ...]:
    """What the trace records of an object: position, then steer and turret heading if any."""
    out = [obj.x, obj.y]
    if getattr(obj, "is_robot", False):
        out.append(obj.get_steer_heading(-1))
        if hasattr(obj, "set_turret_heading"):
            out.append(obj.get_turret_heading(-1))
    return tuple(out)


def replay(scene_path: Path, trace_path: Path, monkeypatch: Any = None,
           math_seed: int | None = None, options: dict[str, str] | None = None) -> list[str]:
    """Run ``scene_path`` for as many steps as the trace and return every mismatch (empty: equal).

    ``math_seed``: the trace's Java run seeded ``Math.random()`` with it; the run's
    ``Math.random`` stand-in (``context.java_random("Math.random", ...)``) is seeded the same
    (valid for scenes with one consumer of ``Math.random``).
    """
    steps, frames = read_trace(trace_path)
    if math_seed is not None:
        original = RunContext.java_random

        def java_random(self: RunContext, *key: object) -> JavaRandom:
            if key and key[0] == "Math.random":
                return JavaRandom(math_seed)
            return original(self, *key)

        monkeypatch.setattr(RunContext, "java_random", java_random)
    kernel = Kernel(dsc.load(str(scene_path)), timeout=0, options=options)
    kernel.start_trial()
    world = kernel.world
    assert world is not None
    problems: list[str] = []

    def check(k: Kernel) -> None:
        frame = frames.get(k.steps)
        if frame is None:
            return
        for oid, want in frame.items():
            got = state_of(world.objects[oid])
            if got != want:
                problems.append(f"step {k.steps}, object {oid}: tbsim {got} != TeamBots {want}")

    kernel.run_trial(max_steps=steps, on_step=check)
    assert kernel.steps == steps
    return problems
