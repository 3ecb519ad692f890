"""Build a :class:`World` from a parsed scene, the way TeamBots' loader does (spec §2.8).

Statements are executed in file order. Each ``object`` / ``linearobject`` takes the next id and
one seed; a ``robot`` line takes one id and two seeds (body, then control system). After the last
statement every object takes a zero-length step, then every control system is configured.
Class names resolve only through the plugin registry (and ``--path`` directories).
"""

from __future__ import annotations

import logging
import traceback
from collections.abc import Mapping
from typing import TYPE_CHECKING, Any

from tbsim.errors import SourcePos, TbsimError, TbsimWarning
from tbsim.kernel.context import RunContext
from tbsim.kernel.control import ControlSystem
from tbsim.kernel.names import accepts, resolve_control, resolve_object
from tbsim.kernel.world import TBDictionary, World
from tbsim.plugins.registry import Registry

if TYPE_CHECKING:
    from tbsim.dsc.model import RobotEntity, Scene

MAX_OBJECTS = 1000

log = logging.getLogger(__name__)


class ControllerError(TbsimError):
    """A control system raised: names the robot, its controller and the step (exit status 1)."""

    exit_status = 1

    def __init__(self, message: str, pos: SourcePos | None, team_traceback: str) -> None:
        super().__init__(message, pos)
        self.team_traceback = team_traceback

    def format(self) -> str:
        return (
            f"{super().format()}\n--- traceback from the control system's own code ---\n"
            f"{self.team_traceback.rstrip()}"
        )


def team_traceback(exc: BaseException) -> str:
    """The traceback of ``exc`` without the kernel's own frames."""
    tb = exc.__traceback__
    while tb is not None and tb.tb_frame.f_globals.get("__name__", "").startswith("tbsim.kernel"):
        tb = tb.tb_next
    return "".join(traceback.format_exception(type(exc), exc, tb))


def _source_line(scene: "Scene", pos: SourcePos | None) -> str | None:
    if pos is None:
        return None
    try:
        with open(pos.file, encoding="latin-1") as f:
            for i, line in enumerate(f, 1):
                if i == pos.line:
                    return line
    except OSError:
        return None
    return None


def build_world(
    scene: "Scene",
    registry: Registry,
    first_seed: int,
    options: Mapping[str, str] | None = None,
    seed_resets: Mapping[int, int] | None = None,
    context: RunContext | None = None,
) -> tuple[World, int]:
    """Create every object and control system; returns the world and the next seed.

    The seed counter starts at ``first_seed``; ``seed_resets`` maps an entity index to the value
    a ``seed`` statement standing just before it sets (the first load of a run only, §2.8, §3.5).
    ``context`` is the run's :class:`RunContext` (a fresh one if not given), reachable as
    ``world.context`` and every control system's ``context``.
    """
    from tbsim.dsc.model import LinearObjectEntity, ObjectEntity, RobotEntity

    settings = scene.settings
    world = World(bounds=tuple(settings.bounds))  # type: ignore[arg-type]
    world.context = context if context is not None else RunContext(seed=first_seed)
    world.dictionary = TBDictionary(settings.dictionary_map)
    ctl_options = dict(world.dictionary)
    if options:
        ctl_options.update(options)
    world.options = dict(ctl_options)
    seed = first_seed
    robot_lines: list[tuple[Any, Any]] = []
    if len(scene.entities) > MAX_OBJECTS:
        raise TbsimError(
            f"{len(scene.entities)} objects: TeamBots loads at most {MAX_OBJECTS}",
            scene.entities[MAX_OBJECTS].pos,
        )
    resets = seed_resets or {}
    for ident, e in enumerate(scene.entities):
        seed = resets.get(ident, seed)
        if isinstance(e, RobotEntity):
            factory = _resolve_named(registry, "robot", e.robot_class, e.pos, scene)
            robot = factory()
            robot.init(e.x, e.y, e.theta, 0.0, e.fg, e.bg, e.vision_class, ident, seed)
            seed += 1
            robot.dictionary = world.dictionary
            controller = _make_controller(registry, robot, e, scene)
            controller.robot = robot
            controller.abstract_robot = robot
            controller.seed = seed
            controller.context = world.context
            controller.options = dict(ctl_options)
            seed += 1
            try:
                controller.init()
            except Exception as exc:
                raise ControllerError(
                    f"control system {e.control_class} of robot {ident} raised "
                    f"{type(exc).__name__} in init(): {exc}",
                    e.control_pos,
                    team_traceback(exc),
                ) from exc
            world.objects.append(robot)
            world.robots.append(robot)
            world.controllers.append(controller)
            robot_lines.append((controller, e))
        elif isinstance(e, LinearObjectEntity):
            factory = _resolve_named(registry, "object", e.class_name, e.pos, scene)
            obj = factory()
            if not hasattr(obj, "init_linear"):
                raise TbsimError(
                    f"class conflict for '{e.class_name}': it is not a linear object, "
                    "use an 'object' statement",
                    e.pos,
                    _source_line(scene, e.pos),
                )
            obj.init_linear(e.x1, e.y1, e.x2, e.y2, e.radius, e.fg, e.bg, e.vision_class, ident, seed)
            seed += 1
            world.objects.append(obj)
        elif isinstance(e, ObjectEntity):
            factory = _resolve_named(registry, "object", e.class_name, e.pos, scene)
            obj = factory()
            obj.init(e.x, e.y, e.theta, e.radius, e.fg, e.bg, e.vision_class, ident, seed)
            seed += 1
            world.objects.append(obj)
        else:  # pragma: no cover - the parser produces only these
            raise TypeError(f"unknown entity {e!r}")
    world.ball = next((o for o in world.objects if o.vision_class == 3), None)
    _check_ball(world, scene)
    world.movers = [o for o in world.objects if o.has_dynamics]
    for obj in world.objects:
        bind = getattr(obj, "bind", None)
        if bind is not None:
            bind(world)
    for obj in world.objects:  # the load-time zero step, every object in file order
        obj.step(0, world)
    noise = settings.vision_noise
    for obj in world.objects:
        set_noise = getattr(obj, "set_vision_noise", None)
        if set_noise is not None:
            set_noise(*noise)
    for controller, e in robot_lines:
        try:
            controller.configure()
        except Exception as exc:
            raise ControllerError(
                f"control system {e.control_class} of robot {controller.robot.id} raised "
                f"{type(exc).__name__} in configure(): {exc}",
                e.control_pos,
                team_traceback(exc),
            ) from exc
    return world, seed


def _resolve_named(registry: Registry, kind: str, name: str, pos: SourcePos | None, scene: "Scene") -> Any:
    """An object or robot class by name; a bare name two classes share is logged as a warning."""
    note = resolve_object(registry, kind, name)
    if note:
        log.warning("%s", TbsimWarning(note, pos, _source_line(scene, pos)).format())
    return registry.resolve(kind, name, pos, _source_line(scene, pos))


def _make_controller(registry: Registry, robot: object, e: "RobotEntity", scene: "Scene") -> Any:
    """Resolve and create a robot line's control system, the way Java's class path found it.

    :func:`tbsim.kernel.names.resolve_control` has the rules (the .dsc's folder's domain first);
    when it had to guess between classes that all fit, its note is logged as a warning at the line
    (``--strict`` turns it into an error before the world is built).
    """
    name = e.control_class
    res = resolve_control(registry, name, robot, scene.path)
    if res is None:
        factory = registry.resolve("control", name, e.control_pos, _source_line(scene, e.control_pos))
    else:
        factory = res.factory
        if res.note:
            log.warning("%s", TbsimWarning(res.note, e.control_pos, _source_line(scene, e.control_pos)).format())
    controller = factory()
    _check_controller(controller, robot, e, scene)
    return controller


def _check_controller(controller: object, robot: object, e: "RobotEntity", scene: "Scene") -> None:
    if not isinstance(controller, ControlSystem):
        raise TbsimError(
            f"class conflict for '{e.control_class}': it is not a control system",
            e.control_pos,
            _source_line(scene, e.control_pos),
        )
    wanted = getattr(controller, "robot_kind", None)
    have = getattr(robot, "robot_kind", None)
    if not accepts(controller, robot):
        raise TbsimError(
            f"class conflict for '{e.control_class}': it is a control system for {wanted} robots, "
            f"but {e.robot_class} is a {have} robot",
            e.control_pos,
            _source_line(scene, e.control_pos),
        )


def _check_ball(world: World, scene: "Scene") -> None:
    from tbsim.soccer.ball import GolfBallSim

    needs_ball = [r for r in world.robots if getattr(r, "robot_kind", None) == "SocSmall"]
    if not needs_ball:
        return
    entity = scene.entities[needs_ball[0].id]
    if world.ball is None:
        raise TbsimError(
            "SocSmallSim robots need a ball: there is no object with vision class 3 "
            "(a GolfBallSim) in the description",
            entity.pos,
            _source_line(scene, entity.pos),
        )
    if not isinstance(world.ball, GolfBallSim):
        bad = scene.entities[world.ball.id]
        raise TbsimError(
            "the first object with vision class 3 must be the ball (a GolfBallSim), "
            f"not {type(world.ball).__name__}",
            bad.pos,
            _source_line(scene, bad.pos),
        )
