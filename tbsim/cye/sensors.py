"""The sensor side of the Cye's API: what ``SimpleCye`` control systems read.

Obstacles and kin work as on the N150 robots (the original's code is the same, and so is the
code here: :class:`tbsim.forage.sensors.N150Sensors`). Vision differs:

* it sees an object's **closest point** (not its centre), up to 3.0 m, within ±50° of the **steer**
  heading (the Cye has no turret);
* each vector goes through the vision noise: its length times (1 − n₁), its heading times
  (1 − n₂), where n₁, n₂ are Gaussian draws (``visionnoise`` mean and deviation; none by
  default, and then the vector is still rebuilt by ``setr``/``sett``, which rounds).

The Gaussian sampler of TeamBots keeps its generator and its spare value in ``static`` fields,
shared by every Cye of a run (the run context's shared state here).
"""

from __future__ import annotations

from math import sqrt
from typing import Any

from tbsim import jmath as jm
from tbsim.forage.sensors import N150Sensors
from tbsim.geometry.units import best_turn_rad, deg_to_rad
from tbsim.geometry.vec2 import Vec2
from tbsim.jrandom import JavaRandom

VISION_RANGE = 3.0
VISION_FOV_DEG = 100
VISION_FOV_RAD = deg_to_rad(100)
#: the seed of the sampler every Cye makes in its constructor
DEFAULT_NOISE_SEED = 31337


class GaussianSampler:
    """TeamBots' ``GaussianSampler`` (polar Box–Muller on a ``Random``) with static state."""

    def __init__(self, shared: dict[str, Any], seed: int) -> None:
        shared["ur"] = JavaRandom(seed)
        shared["iset"] = False
        shared["gset"] = 0.0
        self.shared = shared

    def draw(self, mean: float, stddev: float) -> float:
        st = self.shared
        ur: JavaRandom = st["ur"]
        if not st["iset"]:
            v1 = v2 = 0.0
            r = a = 1.0
            while r >= a:
                v1 = -1.0 + (1.0 - -1.0) * ur.next_double()
                v2 = -1.0 + (1.0 - -1.0) * ur.next_double()
                r = v1 * v1 + v2 * v2
            fac = sqrt(-2.0 * jm.log(r) / r)
            st["gset"] = v1 * fac
            st["iset"] = True
            res = v2 * fac
        else:
            st["iset"] = False
            res = st["gset"]
        return mean + res * stddev


class CyeSensors(N150Sensors):
    """Mixin of :class:`tbsim.cye.robot.SimpleCyeSim`: N150 obstacles and kin, Cye vision."""

    def _init_cye_sensors(self) -> None:
        self._init_sensors()
        self.noise_mean = 0.0
        self.noise_stddev = 0.0
        self._sampler: GaussianSampler | None = None
        self._sampler_seed = DEFAULT_NOISE_SEED

    def _bind_cye_sensors(self, world: Any) -> None:
        self._bind_sensors(world)
        shared = world.context.shared_state("GaussianSampler") if world.context else {}
        self._sampler = GaussianSampler(shared, self._sampler_seed)

    def get_steer_heading(self, t: int = -1) -> float:
        """The body heading, in [0, 2π]."""
        return self.steer.t  # type: ignore[attr-defined,no-any-return]

    def set_vision_noise(self, mean: float, stddev: float, seed: int) -> None:
        """The ``visionnoise`` statement: a new sampler (it resets the shared generator)."""
        self.noise_mean = mean
        self.noise_stddev = stddev
        self._sampler_seed = seed
        world = getattr(self, "world", None)
        if world is not None:
            shared = world.context.shared_state("GaussianSampler") if world.context else {}
            self._sampler = GaussianSampler(shared, seed)

    def _noise(self) -> float:
        sampler = self._sampler
        if sampler is None:
            return 0.0
        return sampler.draw(self.noise_mean, self.noise_stddev)

    def get_visual_objects(self, t: int, channel: int) -> list[Vec2]:
        """Egocentric closest-point vectors of the objects of class ``channel`` in view."""
        if t > self._vis_last or channel != self._vis_channel or t == -1:
            if t != -1:
                self._vis_last = t
            self._vis_channel = channel
            px = self.x
            py = self.y
            heading = self.steer.t  # type: ignore[attr-defined]
            seen = []
            for o in self._others:
                if o.vision_class != channel:
                    continue
                v = o.closest_point(px, py)
                n = self._noise()
                v.setr(v.r * (1.0 - n))
                n = self._noise()
                v.sett(v.t * (1.0 - n))
                if v.r < VISION_RANGE and abs(best_turn_rad(heading, v.t)) < VISION_FOV_RAD / 2:
                    seen.append(v)
            self._vis = seen
        return [Vec2(v.x, v.y) for v in self._vis]

    def get_visual_sizes(self, t: int, channel: int) -> list[float]:
        return []

    def get_visual_axes(self, t: int, channel: int) -> list[float]:
        return []
