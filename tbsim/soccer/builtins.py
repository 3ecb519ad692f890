"""Built-in plugin: registers the SoccerBots classes and the static obstacles.

Registered under their fully qualified Java names, with the bare class names as aliases, exactly
the way a third-party plugin registers its classes.
"""

from __future__ import annotations

from tbsim.kernel.control import ControlSystem
from tbsim.objects.obstacle import ObstacleInvisibleSim, ObstacleSim
from tbsim.plugins import hookimpl
from tbsim.soccer.ball import GolfBallNoiseSim, GolfBallSim
from tbsim.soccer.field import SocFieldSmallSim
from tbsim.soccer.robot import SocSmallSim

OBJECTS = (SocFieldSmallSim, ObstacleSim, ObstacleInvisibleSim, GolfBallSim, GolfBallNoiseSim)
ROBOTS = (SocSmallSim,)


@hookimpl
def tbsim_register(register):  # type: ignore[no-untyped-def]
    for cls in OBJECTS:
        register("object", cls.java_name, cls, aliases=(cls.java_name.rsplit(".", 1)[-1],))
    for cls in ROBOTS:
        register("robot", cls.java_name, cls, aliases=(cls.java_name.rsplit(".", 1)[-1],))
    # TeamBots' own base class: a legal control class in a .dsc that drives nothing (idle robots).
    register(
        "control",
        "EDU.gatech.cc.is.abstractrobot.ControlSystemSS",
        IdleControlSystem,
        aliases=("ControlSystemSS", "EDU.gatech.cc.is.abstractrobot.ControlSystemS", "ControlSystemS"),
    )


class IdleControlSystem(ControlSystem):
    """The bare ``ControlSystemSS``: every step returns OK and commands nothing."""
