"""The TBSim kernel: build a world from a scene and step it."""

from tbsim.kernel.context import RunContext
from tbsim.kernel.control import DONE, ERROR, OK, ControlSystem
from tbsim.kernel.kernel import DEFAULT_MATH, Kernel
from tbsim.kernel.loader import ControllerError, build_world
from tbsim.kernel.results import RunResult, TrialResult
from tbsim.kernel.world import TBDictionary, World

__all__ = [
    "DEFAULT_MATH",
    "DONE",
    "ERROR",
    "OK",
    "ControlSystem",
    "ControllerError",
    "Kernel",
    "RunContext",
    "RunResult",
    "TBDictionary",
    "TrialResult",
    "World",
    "build_world",
]
