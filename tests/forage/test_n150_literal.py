"""The optimised N150 (inlined loops, prefilters, caches) gives the bits of the literal pseudo-code."""

from __future__ import annotations

import pytest

from tbsim import dsc
from tbsim.kernel import Kernel

from literal_n150 import make_literal

N150 = "EDU.gatech.cc.is.abstractrobot.MultiForageN150Sim"
SIM = "EDU.gatech.cc.is.simulation"
CORAL = "EDU.cmu.cs.coral.simulation"

SCENE = f"""bounds -5 5 -5 5
seed 11
timestep 100
robot {N150} forage 0 -1.5 0 x000000 xFF0000 2
robot {N150} forage 0 1.5 1.0 x000000 xFF0000 2
robot {N150} forage 1.5 0.2 3.0 x000000 xFF0000 3
robot {N150} forage -2.0 -0.45 1.5 x000000 xFF0000 2
robot {N150} forage 2.5 -0.2 4.5 x000000 xFF0000 2
robot {N150} forage 0 2.15 1.6 x000000 xFF0000 2
object {SIM}.ObstacleSim -2.0 -1.0 0 0.30 xC0C0C0 x000000 2
object {SIM}.ObstacleSim 2.0 2.0 0 0.10 xC0C0C0 x000000 2
object {SIM}.ObstacleSim 0 0.4 0 0.40 x0000FF x000000 4
object {CORAL}.PolygonObstacleSim 2.5 -1.0 0.7 0.5 xC0C0C0 x000000 2
linearobject {CORAL}.LinearObstacleSim -3 2.5 3 2.5 0.1 xC0C0C0 x000000 2
linearobject {CORAL}.LinearObstacleSim -3.5 -3 -1 0.5 0.1 xC0C0C0 x000000 2
linearobject {CORAL}.RoadSim -4 -2.2 4 -2.2 0.4 x00C000 x000000 2
linearobject {CORAL}.SlowTerrainSim 1 -4 1 4 0.3 xB0B000 x000000 2
object {SIM}.BinSim -1 -1 0 0.3 x0000BB x000000 0
object {SIM}.AttractorSim 1.0 -1.2 0 0.0762 x0000FF x000000 0
object {SIM}.AttractorSim -1.2 1.0 0 0.0762 x0000FF x000000 0
object {SIM}.AttractorSim 0.6 1.6 0 0.0762 x0000FF x000000 0
object {SIM}.AttractorPermSim 1.9 0.3 0 0.0762 x0000FF x000000 0
object {SIM}.AttractorSim 0.6 -1.7 0 0.0762 x0000FF x000000 1
object {SIM}.SquiggleBallSim 0.9 1.0 0 0.0762 xFFA000 x000000 0
object {SIM}.SquiggleBallSim 0.9 0.8 0 0.0762 xFFA000 x000000 0
object {SIM}.SquiggleBallSim -0.5 -0.5 0 0.0762 xFFA000 x000000 0
"""


def _state(world):
    out = []
    for o in world.objects:
        out += [o.x.hex(), o.y.hex(), o.vision_class]
        if o.is_robot:
            out += [o.st.hex(), o.turret.hex(), o.last_traversability, o.in_reverse,
                    o.gripper_closed, o.trigger_mode, o.display_string]
    return out


@pytest.mark.parametrize("domain", ["Domains/Forage", "Domains/ForageAAAI97"])
def test_optimised_robot_matches_the_literal_pseudo_code(domain):
    scene = dsc.parse_text(SCENE, f"{domain}/forage.dsc")
    fast = Kernel(scene, timeout=10**9)
    literal = Kernel(scene, timeout=10**9)
    fast.start_trial()
    literal.start_trial()
    for r in literal.world.robots:
        make_literal(r)
    events = 0
    for step in range(400):
        fast.step()
        literal.step()
        assert _state(fast.world) == _state(literal.world), f"diverged at step {step}"
    events = len(fast.world.forage_ledger.events)
    assert events == len(literal.world.forage_ledger.events)
    assert events > 0  # the run exercised pick-ups
