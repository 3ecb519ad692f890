"""How an environment injects its actions into the unchanged kernel: external control systems.

The kernel calls every control system's ``step()`` before the physics, in file order; an
environment cannot return from the middle of that call, so it works the other way round: it
leaves its action with the control system *before* running a kernel step, and the control system
uses it when the kernel calls it. Two kinds:

* :class:`ExternalControl` — a plain control system for any SocSmall robot: it applies the last
  :class:`Command` (heading, speed, kick) every step. Register name ``tbsim.envs.ExternalControl``
  (alias ``ExternalControl``), so a .dsc can mark a robot as driven from outside.
* :func:`external_learner_class` — a subclass of one of the scenario's *native* learning
  controllers (``LearningShooter``, ``LearningInterceptor``, any ``LearningControlSystem``)
  whose agent is an :class:`ExternalAgent`: the decision comes from the environment, while the
  observations, the action execution (the shooter's aim-and-kick, the interceptor's steering),
  the decision interval and the episode bookkeeping are the native controller's own code. The
  agent sees exactly the observations the native learner would see, and the tests check that
  the environment hands out the same ones.

Neither changes anything in the robots, the ball or the kernel.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from tbsim import jmath as jm
from tbsim.errors import TbsimError
from tbsim.kernel.control import OK, ControlSystem

__all__ = [
    "EXTERNAL_CONTROL_NAMES",
    "HOLD",
    "Command",
    "ExternalAgent",
    "ExternalControl",
    "apply_command",
    "external_learner_class",
]

#: Names under which :class:`ExternalControl` is registered (the first is canonical).
EXTERNAL_CONTROL_NAMES = ("tbsim.envs.ExternalControl", "ExternalControl")


@dataclass(frozen=True, slots=True)
class Command:
    """One step's actuator command for a SocSmall robot.

    ``heading`` is a field heading in radians (``None`` keeps the current steering target),
    ``speed`` a fraction of the top speed (clipped to [0, 1] by the robot), ``kick`` asks for a
    kick when ``can_kick()`` is true (the simulator's ``kick()`` does not check it)."""

    heading: float | None = None
    speed: float = 0.0
    kick: bool = False


#: Stand still, keep the heading (warm-up steps, before the first action).
HOLD = Command()


def apply_command(robot: Any, command: Command, referee: Any = None) -> bool:
    """Set the robot's actuators from ``command``; returns True if it kicked the ball.

    A kick is reported to the episode referee (shooting's "ball came to rest after the kick"
    rule needs to know), exactly as the native shooter reports its kicks."""
    if command.heading is not None:
        robot.set_steer_heading(-1, command.heading)
    robot.set_speed(-1, command.speed)
    if command.kick and robot.ball is not None and robot.can_kick(-1):
        robot.kick(-1)
        if referee is not None:
            referee.report_kick()
        return True
    return False


def bearing_to_ball(robot: Any) -> float:
    """Field bearing robot → ball centre (radians), with the project's math mode."""
    ball = robot.ball if robot.ball is not None else robot.world.ball
    return jm.atan2(ball.y - robot.y, ball.x - robot.x)


class ExternalControl(ControlSystem):
    """A robot driven from outside the kernel: applies :attr:`command` every step.

    Until an environment gives it a command it stands still (:data:`HOLD`). A kick is attempted
    on every step whose command asks for one, until it happens; then the kick request is
    consumed (one command, at most one kick)."""

    robot_kind = "SocSmall"

    def configure(self) -> None:
        from tbsim.scenarios.referee import find_referee

        self.command: Command = HOLD
        self.referee = find_referee(self.robot.world)
        #: kicks made so far (diagnostics)
        self.kicks = 0

    def step(self) -> int:
        command = self.command
        if apply_command(self.robot, command, self.referee):
            self.kicks += 1
            self.command = Command(command.heading, command.speed, False)
        return OK


class ExternalAgent:
    """The decision channel of an external learner: the agent protocol of :mod:`tbsim.learning`
    (``start`` / ``step`` / ``end``) answered with the action the environment left in
    :attr:`pending`.

    It records what the native controller gave it (the observation, the reward sums), so tests
    can check that the environment's observations and rewards are the native path's."""

    def __init__(self, gamma: float) -> None:
        self.gamma = gamma
        self.pending: int | None = None
        self.last_observation: list[float] | None = None
        self.last_reward: float | None = None
        self.last_discount: float | None = None
        #: (reward, observation or None) of the last ``end`` call
        self.ended: tuple[float, list[float] | None] | None = None
        self.decisions = 0

    def _take(self) -> int:
        action = self.pending
        if action is None:
            raise TbsimError("the learning controller asked for a decision but the environment "
                             "gave none (step the environment, not the kernel)")
        self.pending = None
        self.decisions += 1
        return action

    def start(self, observation: list[float]) -> int:
        self.last_observation = observation
        self.last_reward = None
        self.ended = None
        return self._take()

    def step(self, reward: float, observation: list[float], discount: float | None = None) -> int:
        self.last_observation = observation
        self.last_reward = reward
        self.last_discount = discount
        return self._take()

    def end(self, reward: float, observation: list[float] | None = None,
            discount: float | None = None) -> None:
        self.ended = (reward, observation)
        self.last_reward = reward
        self.last_discount = discount

    def set_learning(self, on: bool) -> None:
        """The environment's user learns (or not); nothing to switch here."""


_LEARNER_CLASSES: dict[type, type] = {}


def external_learner_class(native: type) -> type:
    """The subclass of the native learning controller ``native`` that takes its decisions (and,
    in continuous mode, its low-level commands) from an environment.

    ``command``: ``None`` (discrete mode) carries the decision out with the native behaviour;
    a :class:`Command` (continuous mode) is applied instead, with heading given relative to
    the bearing robot → ball when :attr:`command_relative` is set."""
    cls = _LEARNER_CLASSES.get(native)
    if cls is not None:
        return cls

    def obtain_agent(self: Any) -> ExternalAgent:
        # replaces the native learner store: no weights, decisions from the environment
        self.learner_name = f"external:{type(self).__name__}@{self.robot.id}"
        return ExternalAgent(self.settings.gamma)

    def act(self: Any) -> None:
        command = self.command
        if command is None:
            native.act(self)
            return
        if command.heading is not None and self.command_relative:
            command = Command(bearing_to_ball(self.robot) + command.heading, command.speed,
                              command.kick)
        if apply_command(self.robot, command, self.referee):
            self.command = Command(self.command.heading, self.command.speed, False)

    def make_native_agent(self: Any) -> Any:
        """A fresh agent exactly as the native controller would build it here (same tile
        offsets, same exploration seed): learning through the environment with it reproduces
        the native run of the same seed."""
        return self.new_agent(self.settings)

    cls = type(
        f"External{native.__name__}",
        (native,),
        {
            "__doc__": f"{native.__name__} whose decisions come from a tbsim environment.",
            "__module__": __name__,
            "command": None,
            "command_relative": True,
            "native_class": native,
            "obtain_agent": obtain_agent,
            "act": act,
            "make_native_agent": make_native_agent,
        },
    )
    _LEARNER_CLASSES[native] = cls
    return cls
