"""Localisation landmarks: ``LandmarkSim`` and ``ColorTransitionSim`` (simulator spec §7.2).

Both are static circular obstacles exactly like ``ObstacleSim`` for N150 robots and squiggle
balls (a ``ColorTransitionSim``'s ``checkCollision`` is false, which only Cye-type code calls).
"""

from __future__ import annotations

from tbsim.objects.obstacle import ObstacleSim


class LandmarkSim(ObstacleSim):
    java_name = "EDU.cmu.cs.coral.simulation.LandmarkSim"


class ColorTransitionSim(LandmarkSim):
    java_name = "EDU.cmu.cs.coral.simulation.ColorTransitionSim"
