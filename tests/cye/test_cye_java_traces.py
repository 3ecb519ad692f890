"""tbsim reproduces TeamBots 2.0e's Cye domains bit for bit (exact math).

Reference data: Java traces in ``data/`` (see data/README.md). Java draws three things from
unseeded generators: each Cye ball's place and heading (a clock-seeded ``Random`` and
``Math.random()``), GoToBall's way points and generator (``new Random()``) and its noise's first
timer and heading (``Math.random()``). The replay gives tbsim those values, as Java had them when
it drew them (the balls' before the load-time zero step), and then compares what is
deterministic: every Cye's position, heading, trailer hitch position and trailer heading, and
every ball's position and velocity, at every recorded frame, for the whole trace. The balls'
state after loading (position, velocity and the state of their ``Random(seed)``, seeded from the
.dsc as in Java) is compared too. ``cyesoccer_noise.dsc`` adds ``vision_noise``: the Gaussian
sampler (seeded from the .dsc, its state shared by every Cye as Java's statics are) is compared
through what the robot then does.
"""

from __future__ import annotations

import pytest

from cye_trace import DATA, read_trace, replay

CASES = [
    ("cye_java_trace.txt", "Cye/cye.dsc", 3000),
    ("cye_collisions_java_trace.txt", "cye_collisions.dsc", 1500),
    ("cyesoccer_java_trace.txt", "CyeSoccer/CyeSoccer.dsc", 12001),
    ("cyesoccer_crowd_java_trace.txt", "cyesoccer_crowd.dsc", 6000),
    ("cyesoccer_noise_java_trace.txt", "cyesoccer_noise.dsc", 4000),
]


def _every_robot_was_stopped(kernel) -> None:  # type: ignore[no-untyped-def]
    # each robot ran into something: a disc, the polygon, the wall, another Cye
    assert all(r.blocked_steps > 0 for r in kernel.world.robots)


def _vision_was_noisy(kernel) -> None:  # type: ignore[no-untyped-def]
    assert [r.noise_stddev for r in kernel.world.robots] == [0.05]


def _both_balls_were_pushed(kernel) -> None:  # type: ignore[no-untyped-def]
    balls = [o for o in kernel.world.objects if hasattr(o, "pushes")]
    assert [b.java_name for b in balls] == ["CyeBallNoiseSim", "CyeBallSim"]
    assert all(b.pushes > 0 for b in balls)
    assert sum(b.ball_hits for b in balls) > 0  # one ball pushing the other


#: what each reference scene is there to exercise (checked on tbsim's side after the replay)
COVERAGE = {"cye_collisions.dsc": _every_robot_was_stopped,
            "cyesoccer_crowd.dsc": _both_balls_were_pushed,
            "cyesoccer_noise.dsc": _vision_was_noisy}


@pytest.mark.parametrize("trace_name, scene, steps", CASES, ids=[c[1] for c in CASES])
def test_tbsim_reproduces_the_java_trace(trace_name: str, scene: str, steps: int) -> None:
    trace = read_trace(trace_name)
    assert trace["end"][0] == steps and len(trace["frames"]) >= 60
    problems, kernel = replay(DATA / scene, trace, steps)
    assert not problems, "\n".join(problems)
    if scene in COVERAGE:
        COVERAGE[scene](kernel)
