"""The episode referee: many learning episodes inside one TeamBots kernel trial.

A referee is a simulated object placed **last** in the description, so its ``step`` runs after
the physics of every other object. Each step it judges the transition that just happened (a goal,
a miss, an interception, or nothing), hands the reward to the learning controllers, and when an
episode ends it records the outcome and repositions the ball and robots for the next one. The
ball, robots and their physics are the unchanged SoccerBots classes; the referee only adds
episodes around them (and, where a scenario says so, switches off SoccerBots' own referee rules
that would disturb an episode: the 60 s shot clock and the stuck-ball reset).

Timeline of kernel step k (controllers, then physics, then the referee)::

    controllers: read s_k, get r_{k-1} from referee.last_reward, act     (agent.start / step)
    physics:     robots and ball move
    referee:     judge the transition; terminal or time cap -> listeners' episode_end(...),
                 record, place the next episode's start state (seen by the controllers at k+1)

Episode randomness comes from :func:`episode_seed` (the referee's loader seed, which derives from
the run seed, and the episode index) and nothing else, so a run started at episode ``e`` with the
saved learner reproduces an uninterrupted run bit for bit.
"""

from __future__ import annotations

from collections import Counter
from collections.abc import Callable
from dataclasses import asdict, dataclass
from typing import TYPE_CHECKING, Any, Protocol

import numpy as np

from tbsim.errors import TbsimError
from tbsim.objects.base import SimulatedObject
from tbsim.scenarios.options import OptionReader
from tbsim.soccer.ball import SHOT_CLOCK

if TYPE_CHECKING:
    from tbsim.kernel.world import World

__all__ = [
    "EpisodeListener",
    "EpisodeRecord",
    "EpisodeReferee",
    "episode_seed",
    "find_referee",
    "WAITING",
    "WARMUP",
    "PLAY",
    "FINISHED",
]

WAITING, WARMUP, PLAY, FINISHED = "waiting", "warmup", "play", "finished"
_MASK64 = (1 << 64) - 1


def referee_options(max_steps: int, step_reward: float) -> tuple[tuple[Any, ...], ...]:
    """The options every episode referee reads (``declared_options`` rows: name, type, default,
    meaning, lo, hi), with a scenario's own time cap and step reward as defaults."""
    return (
        ("episodes", "int", 0, "episodes to play (0: until the kernel's timeout)", 0),
        ("first_episode", "int", 0, "index of the first episode (to resume a run)", 0),
        ("decision_interval", "int", 1, "simulation steps per decision", 1),
        ("max_steps", "int", max_steps, "decisions before an episode is truncated", 1),
        ("reward_step", "float", step_reward, "reward of every step that ends nothing"),
        ("stuck_reset", "bool", False, "keep SoccerBots' stuck-ball reset during episodes"),
        ("shot_clock", "bool", False, "keep SoccerBots' 60 s shot clock during episodes"),
    )


def episode_seed(referee_seed: int, episode: int) -> int:
    """The one integer that fixes an episode's randomness (start state and ball kick noise)."""
    ss = np.random.SeedSequence([int(referee_seed) & _MASK64, int(episode)])
    return int(ss.generate_state(1, np.uint64)[0])


@dataclass(frozen=True)
class EpisodeRecord:
    """What one episode gave: its undiscounted return, length and how it ended.

    ``last_reward`` is the reward of the episode's last transition (the terminal reward, or the
    step reward at the time cap): what the listeners' ``episode_end`` received, and what
    :attr:`EpisodeReferee.last_reward` holds while the observers run."""

    episode: int
    #: the undiscounted return (sum of every transition's reward, ``last_reward`` included)
    reward: float
    #: simulation steps (50 ms) of play, warm-up excluded; = agent decisions at decision_interval 1
    steps: int
    outcome: str
    #: True for a true terminal (goal, miss, interception), False for the time cap
    terminal: bool
    episode_seed: int
    #: reward of the last transition (terminal reward, or the step reward at the time cap)
    last_reward: float

    def as_dict(self) -> dict[str, Any]:
        return asdict(self)


class EpisodeListener(Protocol):
    """A learning controller: told synchronously when its episode ends (before the reset)."""

    def episode_end(self, referee: "EpisodeReferee", reward: float, truncated: bool) -> None: ...


def find_referee(world: "World") -> "EpisodeReferee | None":
    """The world's episode referee, if it has one."""
    for obj in world.objects:
        if getattr(obj, "is_episode_referee", False):
            return obj  # type: ignore[no-any-return]
    return None


class EpisodeReferee(SimulatedObject):
    """Base class: episode bookkeeping, rewards, time cap; subclasses define a scenario through
    :meth:`configure_scenario`, :meth:`start_episode`, :meth:`judge` and
    :meth:`terminal_reward`."""

    has_dynamics = True
    is_episode_referee = True
    java_name = "tbsim.scenarios.EpisodeReferee"
    #: scenario name written to result files
    scenario = "episodes"
    #: default time cap in decisions (option ``max_steps``)
    DEFAULT_MAX_STEPS = 200
    #: steps between the start placement and the first observation (a position history)
    WARMUP_STEPS = 0
    #: default reward of every non-terminal transition (option ``reward_step``)
    DEFAULT_STEP_REWARD = -1.0

    def init(self, x, y, theta, radius, fg, bg, vision_class, id, seed):  # type: ignore[no-untyped-def]
        super().init(x, y, theta, radius, fg, bg, vision_class, id, seed)
        self.listeners: list[EpisodeListener] = []
        self.observers: list[Callable[[EpisodeRecord], None]] = []
        self.records: list[EpisodeRecord] = []
        self.phase = WAITING
        self.episode = -1
        self.steps = 0
        self.ret = 0.0
        self.last_reward = 0.0
        self.current_seed = 0
        self.dt = 0.05
        self.kicked = False

    # -- set-up ----------------------------------------------------------------------------
    def bind(self, world: "World") -> None:
        self.world = world
        self.ball = world.ball
        if self.ball is None:
            raise TbsimError(f"{type(self).__name__} needs a ball (an object with vision class 3)")
        if not world.movers or world.movers[-1] is not self:
            raise TbsimError(
                f"{type(self).__name__} must be the last object of the description (after the "
                "robots), so that it judges each step after all the physics"
            )
        opts: dict[str, str] = dict(world.dictionary)
        if world.controllers:  # the dictionary plus --set values, as every control system sees them
            opts.update(world.controllers[0].options)
        reader = OptionReader(opts, type(self).__name__)
        self.options = reader
        self.episodes_limit = reader.int("episodes", 0, lo=0)
        self.first_episode = reader.int("first_episode", 0, lo=0)
        self.decision_interval = reader.int("decision_interval", 1, lo=1)
        self.max_steps = reader.int("max_steps", self.DEFAULT_MAX_STEPS, lo=1)
        self.sim_cap = self.max_steps * self.decision_interval
        self.step_reward = reader.float("reward_step", self.DEFAULT_STEP_REWARD)
        self.stuck_rule = reader.bool("stuck_reset", False)
        self.shot_clock_rule = reader.bool("shot_clock", False)
        self.configure_scenario(reader, world)

    def add_listener(self, listener: EpisodeListener) -> None:
        if listener not in self.listeners:
            self.listeners.append(listener)

    def add_observer(self, callback: Callable[[EpisodeRecord], None]) -> None:
        """``callback(record)`` after every episode (progress bars, result files, checkpoints).

        Observers run inside the referee's step, after the listeners' ``episode_end`` and
        *before* the next episode is placed: the world is still in the episode's final state
        (the Gymnasium environments observe the terminal state there). ``record.last_reward``
        is the last transition's reward."""
        self.observers.append(callback)

    @property
    def finished(self) -> bool:
        return self.phase == FINISHED

    @property
    def playing(self) -> bool:
        return self.phase == PLAY

    def report_kick(self) -> None:
        """A controller kicked the ball in this episode (shooting's "came to rest" miss needs it)."""
        self.kicked = True

    # -- scenario hooks --------------------------------------------------------------------
    def configure_scenario(self, options: OptionReader, world: "World") -> None:
        """Read the scenario's options and pick the robots' roles."""

    def start_episode(self, rng: np.random.Generator, noise_seed: int) -> None:
        """Place the ball and robots for a new episode (draws from ``rng`` only)."""
        raise NotImplementedError

    def judge(self) -> str | None:
        """After a step's physics: the terminal outcome, or None to go on."""
        raise NotImplementedError

    def terminal_reward(self, outcome: str) -> float:
        raise NotImplementedError

    def maintain_rules(self) -> None:
        """Every step, after judging: keep SoccerBots' referee rules off where configured."""
        ball = self.ball
        if not self.shot_clock_rule:
            ball.shotclock = SHOT_CLOCK
        if not self.stuck_rule and ball.avg < 1.0:
            ball.avg = 1.0  # the ball's smoothed displacement stays above its 0.01 m threshold

    def snapshot(self) -> dict[str, Any]:
        """Scenario configuration for result files."""
        return {
            "scenario": self.scenario,
            "max_steps": self.max_steps,
            "decision_interval": self.decision_interval,
            "reward_step": self.step_reward,
            "stuck_reset": self.stuck_rule,
            "shot_clock": self.shot_clock_rule,
        }

    # -- the step ----------------------------------------------------------------------------
    def step(self, dt_ms: int, world: "World") -> None:
        if dt_ms == 0:  # the load-time zero step: the first episode starts here
            if self.phase == WAITING:
                self.episode = self.first_episode - 1
                self._next_episode()
                if self.phase != FINISHED:
                    self.maintain_rules()
            return
        self.dt = dt_ms / 1000.0
        phase = self.phase
        if phase == PLAY:
            self.steps += 1
            outcome = self.judge()
            if outcome is not None:
                self._finish(outcome, self.terminal_reward(outcome), truncated=False)
            elif self.steps >= self.sim_cap:
                self._finish("timeout", self.step_reward, truncated=True)
            else:
                self.last_reward = self.step_reward
                self.ret += self.step_reward
        elif phase == WARMUP:
            self.warmup_left -= 1
            if self.warmup_left <= 0:
                self.phase = PLAY
        if self.phase != FINISHED:
            self.maintain_rules()

    def skip_to_next_episode(self) -> None:
        """Abandon the current episode and place the next one, between two kernel steps.

        No record is written and no listener or observer is called: episode ``e`` simply
        stops, and episode ``e + 1`` is placed with its usual seed (:func:`episode_seed`), as
        the referee places it after a normal end — so it is the episode a run resumed at
        ``e + 1`` plays. The Gymnasium environments call it for a mid-episode ``reset()`` or a
        ``TimeLimit`` truncation instead of rebuilding the world. Learners get no
        ``episode_end`` for the abandoned episode; their next step starts episode ``e + 1``.
        """
        if self.phase == WAITING:
            raise TbsimError("skip_to_next_episode() before the trial started: no episode yet")
        if self.phase == FINISHED:
            raise TbsimError("skip_to_next_episode() after the last episode: the run is over")
        self._next_episode()
        if self.phase != FINISHED:
            self.maintain_rules()  # as the referee's step does after placing an episode

    def _finish(self, outcome: str, reward: float, truncated: bool) -> None:
        self.ret += reward
        self.last_reward = reward
        for listener in self.listeners:
            listener.episode_end(self, reward, truncated)
        record = EpisodeRecord(self.episode, self.ret, self.steps, outcome, not truncated,
                               self.current_seed, last_reward=reward)
        self.records.append(record)
        for callback in self.observers:
            callback(record)
        self._next_episode()

    def _next_episode(self) -> None:
        self.episode += 1
        if self.episodes_limit and self.episode >= self.episodes_limit:
            self.phase = FINISHED
            return
        seed = episode_seed(self.seed, self.episode)
        self.current_seed = seed
        self.steps = 0
        self.ret = 0.0
        self.last_reward = 0.0
        self.kicked = False
        self.start_episode(np.random.default_rng([seed, 0]), seed)
        self.warmup_left = self.WARMUP_STEPS
        self.phase = WARMUP if self.WARMUP_STEPS > 0 else PLAY

    # -- reporting and drawing -------------------------------------------------------------
    def report(self) -> dict[str, Any]:
        n = len(self.records)
        return {
            "scenario": self.scenario,
            "episodes": n,
            "outcomes": dict(Counter(r.outcome for r in self.records)),
            "mean_return": (sum(r.reward for r in self.records) / n) if n else None,
        }

    def state_text(self) -> str:
        return f"{self.scenario} episode {self.episode} step {self.steps} return {self.ret:g}"
