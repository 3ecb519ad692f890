"""RescueVanSim's pickup and drop against a TeamBots 2.0e trace (data/README.md).

``vanpickup.dsc`` drives one van with a test control system (``d3pickup`` in the Java run, the
:class:`FetchPeople` below in tbsim: the same rules, step for step): head for the closest
visible person (vision class 0) while carrying fewer than two, ``pickup`` within 150 m; then head
for the origin and ``drop`` one within 10 m. The van's and the people's positions every 10 steps
and the step of every pickup (with its result) and drop must equal the Java run's. The people
dropped more than 1 m from the origin stay visible, so the van keeps fetching them again.
"""

from __future__ import annotations

from pathlib import Path

from tbsim import dsc
from tbsim.geometry.vec2 import Vec2
from tbsim.kernel import Kernel
from tbsim.kernel.control import OK
from tbsim.plugins import build_registry
from tbsim.roads.control import ControlSystemRescueVan
from trace_kit import read_trace, state_of

DATA = Path(__file__).parent / "data"


class FetchPeople(ControlSystemRescueVan):
    """tbsim's copy of the trace's d3pickup control system; logs (t, event) in ``events``."""

    def configure(self) -> None:
        self.robot.set_base_speed(20.0)
        self.events: list[tuple[int, str]] = []

    def step(self) -> int:
        robot = self.robot
        t = robot.get_time()
        p = robot.get_position(t)
        n = robot.get_num_objects_carrying(t)
        people = robot.get_visual_objects(t, 0)
        goal = None
        if n < 2 and people:
            for v in people:
                if goal is None or v.r < goal.r:
                    goal = v
            if goal.r < 150:
                self.events.append((t, f"pickup {'true' if robot.pickup(t) else 'false'}"))
        else:
            goal = Vec2(-p.x, -p.y)
            if goal.r < 10 and n > 0:
                robot.drop(t)
                self.events.append((t, "drop"))
        robot.set_steer_heading(t, goal.t)
        robot.set_speed(t, 1.0)
        return OK


def test_pickup_and_drop_follow_the_teambots_trace():
    trace = DATA / "vanpickup.trace"
    steps, frames = read_trace(trace)
    java_events = [(int(t), text) for _, _, t, text in
                   (line.split(" ", 3) for line in trace.read_text().splitlines() if line.startswith("G "))
                   if text.startswith(("pickup", "drop"))]
    registry = build_registry()
    registry.register("control", "d3pickup", FetchPeople)
    kernel = Kernel(dsc.load(str(DATA / "Roads" / "vanpickup.dsc")), registry=registry, timeout=0)
    world = kernel.start_trial()
    problems = []

    def check(k: Kernel) -> None:
        for oid, want in frames.get(k.steps, {}).items():
            got = state_of(world.objects[oid])
            if got != want:
                problems.append(f"step {k.steps}, object {oid}: tbsim {got} != TeamBots {want}")

    kernel.run_trial(max_steps=steps, on_step=check)
    assert problems == []
    assert world.controllers[0].events == java_events
    assert sum(e == "drop" for _, e in java_events) > 10  # the fetching loop was exercised
