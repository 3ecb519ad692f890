"""Build a :class:`World` from a parsed scene, the way TeamBots' loader does (spec §2.8).

Statements are executed in file order. Each ``object`` / ``linearobject`` takes the next id and
one seed; a ``robot`` line takes one id and two seeds (body, then control system). After the last
statement every object takes a zero-length step, then every control system is configured.
Class names resolve only through the plugin registry (and ``--path`` directories). The loader knows
no domain: once every entity exists, the ``tbsim_world_built`` hook lets each domain complete and
check the world (soccer finds its ball there) before objects bind and take their zero step.
"""

from __future__ import annotations

import logging
import traceback
from collections.abc import Mapping
from typing import TYPE_CHECKING, Any

from tbsim.dsc.model import MAX_ENTITIES, entity_seeds
from tbsim.errors import (
    OptionError, SourcePos, TbsimError, TbsimWarning, exception_text, raise_all,
)
from tbsim.kernel.context import RunContext
from tbsim.kernel.control import ControlSystem
from tbsim.kernel.names import accepts, resolve_control, resolve_object
from tbsim.kernel.world import TBDictionary, World
from tbsim.plugins.registry import Registry

if TYPE_CHECKING:
    from tbsim.dsc.model import RobotEntity, Scene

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


def controller_error(
    e: "RobotEntity", robot_id: int, exc: BaseException, where: str, at: str = ""
) -> ControllerError:
    """The error for a control system that raised in ``where()`` (``at``: when, if stepping)."""
    return ControllerError(
        f"control system {e.control_class} of robot {robot_id} raised "
        f"{type(exc).__name__} in {where}(){at}: {exception_text(exc)}",
        e.control_pos,
        team_traceback(exc),
    )


def positioned(exc: TbsimError, scene: "Scene", options: Mapping[str, str] | None,
               at: SourcePos | None = None) -> TbsimError:
    """A user error a control system raised (a bad option, a missing weights file), pointed at
    its cause: a bad option at the ``--set`` that gave it (which has no position in the file) or
    at the ``dictionary`` line that did; anything else without a position of its own at ``at``
    (the robot line's control class, when there is one). Never the control system's crash."""
    if isinstance(exc, ControllerError) or exc.pos is not None:
        return exc
    if isinstance(exc, OptionError):
        if options and exc.key in options:
            return OptionError(f"--set {exc.key}={options[exc.key]}: {exc.message}", exc.key)
        spans = scene.dictionary_spans(exc.key)
        if spans is not None:  # at the value (the key, if it has none), with why it is cut short
            message = exc.message
            if spans.comment_cut is not None:
                message += (" (a / starts a comment in a .dsc file, as in TeamBots: quote the"
                            " value to keep it whole)")
            return OptionError(message, exc.key, spans.value, spans.line)
        pos = scene.settings_pos(f"dictionary {exc.key}")
        if pos is not None:
            return OptionError(exc.message, exc.key, pos, _source_line(scene, pos))
    if at is None:
        return exc
    return TbsimError(exc.message, at, _source_line(scene, at))


def _source_line(scene: "Scene", pos: SourcePos | None) -> str | None:
    """The line ``pos`` points at, from the text the scene was parsed from (no file is read)."""
    return scene.source_line(pos)


def build_world(
    scene: "Scene",
    registry: Registry,
    first_seed: int,
    options: Mapping[str, str] | None = None,
    seed_resets: Mapping[int, int] | None = None,
    context: RunContext | None = None,
    hooks: Any = None,
) -> tuple[World, int]:
    """Create every object and control system; returns the world and the next seed.

    The seed counter starts at ``first_seed``; ``seed_resets`` maps an entity index to the value
    a ``seed`` statement standing just before it sets (the first load of a run only, §2.8, §3.5).
    ``context`` is the run's :class:`RunContext` (a fresh one if not given), reachable as
    ``world.context`` and every control system's ``context``. ``hooks`` is the plugin manager's
    ``hook`` relay, whose ``tbsim_world_built`` runs before objects bind.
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
    robot_lines: list[tuple[Any, Any]] = []
    if len(scene.entities) > MAX_ENTITIES:
        raise TbsimError(
            f"{len(scene.entities)} objects: TeamBots loads at most {MAX_ENTITIES} "
            f"(and crashes on object {MAX_ENTITIES + 1})",
            scene.entities[MAX_ENTITIES].pos,
            _source_line(scene, scene.entities[MAX_ENTITIES].pos),
        )
    raise_all(unresolved_classes(scene, registry))
    seeds, next_seed = entity_seeds(scene.entities, first_seed, seed_resets)
    for ident, e in enumerate(scene.entities):
        seed, control_seed = seeds[ident]
        if isinstance(e, RobotEntity):
            factory = _resolve_named(registry, "robot", e.robot_class, e.pos, scene)  # checked above
            robot = factory()
            robot.init(e.x, e.y, e.theta, 0.0, e.fg, e.bg, e.vision_class, ident, seed)
            robot.dictionary = world.dictionary
            controller = _make_controller(registry, robot, e, scene)
            controller.robot = robot
            controller.abstract_robot = robot
            controller.seed = control_seed
            controller.context = world.context
            controller.options = dict(ctl_options)
            try:
                controller.init()
            except TbsimError as exc:
                raise positioned(exc, scene, options, at=e.control_pos) from None
            except (Exception, SystemExit) as exc:
                raise controller_error(e, ident, exc, "init") from exc
            world.objects.append(robot)
            world.robots.append(robot)
            world.controllers.append(controller)
            robot_lines.append((controller, e))
        elif isinstance(e, LinearObjectEntity):
            factory = _resolve_named(registry, "object", e.class_name, e.pos, scene)  # checked above
            obj = factory()
            if not hasattr(obj, "init_linear"):
                raise TbsimError(
                    f"class conflict for '{e.class_name}': it is not a linear object, "
                    "use an 'object' statement",
                    e.pos,
                    _source_line(scene, e.pos),
                )
            obj.init_linear(e.x1, e.y1, e.x2, e.y2, e.radius, e.fg, e.bg, e.vision_class, ident, seed)
            world.objects.append(obj)
        elif isinstance(e, ObjectEntity):
            factory = _resolve_named(registry, "object", e.class_name, e.pos, scene)  # checked above
            obj = factory()
            obj.init(e.x, e.y, e.theta, e.radius, e.fg, e.bg, e.vision_class, ident, seed)
            world.objects.append(obj)
        else:  # pragma: no cover - the parser produces only these
            raise TypeError(f"unknown entity {e!r}")
    if hooks is not None:
        hooks.tbsim_world_built(world=world, scene=scene)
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
        except TbsimError as exc:
            raise positioned(exc, scene, options, at=e.control_pos) from None
        except (Exception, SystemExit) as exc:
            raise controller_error(e, controller.robot.id, exc, "configure") from exc
    return world, next_seed


def _resolve_named(registry: Registry, kind: str, name: str, pos: SourcePos | None, scene: "Scene") -> Any:
    """An object or robot class by name; a bare name two classes share is logged as a warning."""
    note = resolve_object(registry, kind, name)
    if note:
        log.warning("%s", TbsimWarning(note, pos, _source_line(scene, pos)).format())
    return registry.resolve(kind, name, pos)


def _make_controller(registry: Registry, robot: object, e: "RobotEntity", scene: "Scene") -> Any:
    """Resolve and create a robot line's control system (see :func:`_control_factory`)."""
    factory = _control_factory(registry, robot, e, scene)
    controller = factory()
    _check_controller(controller, robot, e, scene)
    return controller


def _control_factory(registry: Registry, robot: object, e: "RobotEntity", scene: "Scene",
                     warn: bool = True) -> Any:
    """Find a robot line's control-system factory, the way Java's class path found the class.

    :func:`tbsim.kernel.names.resolve_control` has the rules (the .dsc's folder's domain first);
    when it had to guess between classes that all fit, its note is logged as a warning at the line
    (``--strict`` turns it into an error before the world is built). ``robot`` may be the robot or
    its class.
    """
    res = resolve_control(registry, e.control_class, robot, scene.path)
    if res is None:
        return registry.resolve("control", e.control_class, e.control_pos)
    if res.note and warn:
        log.warning("%s", TbsimWarning(res.note, e.control_pos, _source_line(scene, e.control_pos)).format())
    return res.factory


def _class_of(factory: Any) -> Any:
    """The class a registered factory makes (a lazy factory imports it), else the factory itself."""
    resolve = getattr(factory, "resolve", None)
    return resolve() if callable(resolve) else factory


def unresolved_classes(scene: "Scene", registry: Registry) -> list[TbsimError]:
    """Every class name of ``scene`` that cannot be loaded, each as an error at its position.

    Resolves exactly as :func:`build_world` does (registry, ``--path`` directories, the domain
    directory's default package) and checks that each control system fits its robot, without
    creating anything, so ``tbsim check`` and ``tbsim run`` report all problems at once.
    """
    from tbsim.dsc.model import LinearObjectEntity, ObjectEntity, RobotEntity

    errors: list[TbsimError] = []
    for e in scene.entities:
        try:
            if isinstance(e, RobotEntity):
                robot = None
                try:
                    robot = _class_of(registry.resolve("robot", e.robot_class, e.pos))
                except TbsimError as exc:
                    errors.append(exc)
                if robot is not None:
                    control = _class_of(_control_factory(registry, robot, e, scene, warn=False))
                    if isinstance(control, type):
                        _check_controller_class(control, robot, e, scene)
                else:
                    registry.resolve("control", e.control_class, e.control_pos)
            elif isinstance(e, (LinearObjectEntity, ObjectEntity)):
                registry.resolve("object", e.class_name, e.pos)
        except TbsimError as exc:
            errors.append(exc)
    unique: dict[str, TbsimError] = {}
    repeats: dict[str, list[int]] = {}
    for exc in errors:  # one report per distinct problem, at its first line
        first = unique.setdefault(exc.message, exc)
        if first is not exc and exc.pos is not None:
            repeats.setdefault(exc.message, []).append(exc.pos.line)
    errors = []
    for message, exc in unique.items():
        lines = repeats.get(message)
        if lines:
            also = ", ".join(str(n) for n in lines)
            exc = TbsimError(f"{message} (also on line{'s' if len(lines) > 1 else ''} {also})", exc.pos)
        if exc.source_line is None:  # the excerpt is read only for what is reported
            exc.source_line = _source_line(scene, exc.pos)
        errors.append(exc)
    return errors


def _check_controller(controller: object, robot: object, e: "RobotEntity", scene: "Scene") -> None:
    if not isinstance(controller, ControlSystem):
        raise _not_a_control_system(e, scene)
    _check_controller_class(type(controller), robot, e, scene)


def _not_a_control_system(e: "RobotEntity", scene: "Scene") -> TbsimError:
    return TbsimError(
        f"class conflict for '{e.control_class}': it is not a control system",
        e.control_pos,
        _source_line(scene, e.control_pos),
    )


def _check_controller_class(control: type, robot: object, e: "RobotEntity", scene: "Scene") -> None:
    """A control-system class must be a ControlSystem written for this robot's type."""
    if not issubclass(control, ControlSystem):
        raise _not_a_control_system(e, scene)
    if not accepts(control, robot):
        wanted = getattr(control, "robot_kind", None)
        have = getattr(robot, "robot_kind", None)
        raise TbsimError(
            f"class conflict for '{e.control_class}': it is a control system for {wanted} robots, "
            f"but {e.robot_class} is a {have} robot",
            e.control_pos,
            _source_line(scene, e.control_pos),
        )

