"""Built-in plugin: registers the SoccerBots classes and the static obstacles, checks a soccer
world's ball, and formats a game's score for ``tbsim run`` and ``tbsim batch``.

Registered under their fully qualified Java names, with the bare class names as aliases, exactly
the way a third-party plugin registers its classes.
"""

from __future__ import annotations

from typing import Any

from tbsim.errors import TbsimError
from tbsim.kernel.control import ControlSystem
from tbsim.plugins import hookimpl, lazy

#: Java name → the class (``module:Class``, imported when a scene first uses it; each class's
#: ``java_name`` is its registered name, as tests/plugins checks).
OBJECTS = {
    "EDU.gatech.cc.is.simulation.SocFieldSmallSim": "tbsim.soccer.field:SocFieldSmallSim",
    "EDU.gatech.cc.is.simulation.ObstacleSim": "tbsim.objects.obstacle:ObstacleSim",
    "EDU.gatech.cc.is.simulation.ObstacleInvisibleSim": "tbsim.objects.obstacle:ObstacleInvisibleSim",
    "EDU.gatech.cc.is.simulation.GolfBallSim": "tbsim.soccer.ball:GolfBallSim",
    "EDU.gatech.cc.is.simulation.GolfBallNoiseSim": "tbsim.soccer.ball:GolfBallNoiseSim",
}
ROBOTS = {"EDU.gatech.cc.is.abstractrobot.SocSmallSim": "tbsim.soccer.robot:SocSmallSim"}


@hookimpl
def tbsim_register(register):  # type: ignore[no-untyped-def]
    for kind, table in (("object", OBJECTS), ("robot", ROBOTS)):
        for name, target in table.items():
            register(kind, name, lazy(target), aliases=(name.rsplit(".", 1)[-1],))
    # TeamBots' own base class: a legal control class in a .dsc that drives nothing (idle robots).
    register(
        "control",
        "EDU.gatech.cc.is.abstractrobot.ControlSystemSS",
        IdleControlSystem,
        aliases=("ControlSystemSS", "EDU.gatech.cc.is.abstractrobot.ControlSystemS", "ControlSystemS"),
    )


class IdleControlSystem(ControlSystem):
    """The bare ``ControlSystemSS``: every step returns OK and commands nothing."""

    #: reads no dictionary / --set option (see tbsim.plugins.options)
    declared_options = ()


@hookimpl
def tbsim_world_built(world, scene):  # type: ignore[no-untyped-def]
    """The ball is the first object of vision class 3, as SocSmallSim finds it; SocSmall robots
    cannot play without one (TeamBots would crash on its first sensor read)."""
    from tbsim.soccer.ball import BALL_VISION_CLASS, GolfBallSim
    from tbsim.soccer.robot import SocSmallSim

    world.ball = next((o for o in world.objects if o.vision_class == BALL_VISION_CLASS), None)
    players = [r for r in world.robots if getattr(r, "robot_kind", None) == SocSmallSim.robot_kind]
    if not players:
        return
    if world.ball is None:
        pos = scene.entities[players[0].id].pos
        raise TbsimError(
            "SocSmallSim robots need a ball: there is no object with vision class 3 "
            "(a GolfBallSim) in the description",
            pos,
            scene.source_line(pos),
        )
    if not isinstance(world.ball, GolfBallSim):
        pos = scene.entities[world.ball.id].pos
        raise TbsimError(
            "the first object with vision class 3 must be the ball (a GolfBallSim), "
            f"not {type(world.ball).__name__}",
            pos,
            scene.source_line(pos),
        )


@hookimpl
def tbsim_report_lines(report):  # type: ignore[no-untyped-def]
    """Each goal as TeamBots prints it (``W E``), then the score."""
    if "west" not in report:
        return None
    lines = [f"{w} {e}" for _, w, e in report.get("goals", ())]
    lines.append(f"West {report['west']} - {report['east']} East")
    return lines


@hookimpl
def tbsim_game_result(reports):  # type: ignore[no-untyped-def]
    """A game's score is the sum over its trials; its goals are every trial's, in order."""
    scored = [r for r in reports if "west" in r]
    if not scored:
        return None
    goals: list[tuple[int, int, int]] = []
    for r in scored:
        goals.extend((int(t), int(w), int(e)) for t, w, e in r.get("goals", ()))
    out: dict[str, Any] = {
        "west_score": sum(int(r["west"]) for r in scored),
        "east_score": sum(int(r["east"]) for r in scored),
        "goals": tuple(goals),
    }
    return out
