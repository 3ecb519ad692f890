"""Java-compatible geometry: TeamBots' ``Vec2`` and ``Units`` with their exact semantics."""

from tbsim.geometry.units import (
    HUGE,
    PI,
    PI2,
    best_turn_deg,
    best_turn_rad,
    clip_deg,
    clip_rad,
    deg_to_rad,
    rad_to_deg,
)
from tbsim.geometry.vec2 import Vec2

__all__ = [
    "HUGE",
    "PI",
    "PI2",
    "Vec2",
    "best_turn_deg",
    "best_turn_rad",
    "clip_deg",
    "clip_rad",
    "deg_to_rad",
    "rad_to_deg",
]
