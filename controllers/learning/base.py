"""The learning control system: a TD(λ) agent from :mod:`tbsim.learning` driving one robot.

Each step, during play, the controller reads its robot's sensors through an adapter, gives the
agent the reward of the last transition (from the episode referee) and the new observation, and
turns the chosen action into steering, speed and kicks. When the referee ends an episode it calls
:meth:`LearningControlSystem.episode_end` *synchronously*, after that step's physics and before it
repositions anything, so the agent's last update sees the true terminal or truncation state.

Decisions every ``decision_interval`` = k steps (an SMDP): the k per-step rewards are summed with
discounting and the bootstrap uses γ^k. The agent lives in the run's context (:mod:`.store`) under
its ``learner`` name, so it persists across episodes and across kernel trials of one run.
"""

from __future__ import annotations

from typing import Any

import numpy as np

import tbsim
from tbsim.errors import OptionError, TbsimError
from tbsim.kernel.control import DONE, OK, ControlSystem
from tbsim.learning import LearningFileError, load_agent, make_agent
from tbsim.scenarios.referee import FINISHED, PLAY, EpisodeReferee, find_referee

from tbsim.controllers.learning import store
from tbsim.controllers.learning.settings import LearnerSettings, read_settings

__all__ = ["LearningControlSystem", "derived_seed"]

_MASK64 = (1 << 64) - 1


def derived_seed(seed: int, stream: int) -> int:
    """An independent 32-bit seed for one use (``stream``) of a control system's loader seed."""
    ss = np.random.SeedSequence([int(seed) & _MASK64, int(stream)])
    return int(ss.generate_state(1, np.uint32)[0])


class LearningControlSystem(ControlSystem):
    """Base class of the shooter and the interceptor; subclasses give the adapter and behaviour."""

    robot_kind = "SocSmall"
    #: the paper's α used when the options give none
    DEFAULT_ALPHA = 0.1
    #: scenario name recorded with saved weights
    scenario = "abstract"
    #: referee class a description should contain, for the error message
    referee_hint = "an episode referee"

    # -- hooks for subclasses --------------------------------------------------------------
    def make_adapter(self) -> Any:
        raise NotImplementedError

    def observe(self, advance: bool = True) -> list[float]:
        """The observation of the current state: the scenario's state variables, clipped to the
        tile coder's ranges.

        Public API (the Gymnasium environments and :meth:`episode_end` rely on it):

        * ``advance=True`` (the controller's own call, once per step before :meth:`act`) also
          moves any observation history on (interception's one-step ball-position history) and
          caches the per-step quantities :meth:`act` needs;
        * ``advance=False`` is *pure*: it changes nothing in the controller, its adapter or the
          world, and returns exactly the values (bit for bit) that the next ``observe()`` will
          return if the world does not move in between — so it can be called after a kernel step
          (or in a referee observer) to see what the controller will see on its next step.
        """
        raise NotImplementedError

    def raw_observation(self) -> list[float]:
        """The state variables of ``observe(advance=False)`` before clipping (spec §6.3: the
        raw values, for diagnostics). Pure, like ``observe(advance=False)``; clipping them with
        ``self.adapter.space.clip`` gives that observation bit for bit."""
        raise NotImplementedError

    def act(self) -> None:
        """Carry out ``self.action`` this step."""
        raise NotImplementedError

    def hold(self) -> None:
        """Stand still (warm-up, after the last episode)."""
        self.robot.set_speed(-1, 0.0)

    def warmup(self) -> None:
        self.hold()

    def episode_started(self) -> None:
        """A new episode's first step (reset per-episode behaviour state)."""

    # -- lifecycle ---------------------------------------------------------------------------
    def configure(self) -> None:
        world = self.robot.world
        referee = find_referee(world)
        if referee is None:
            raise TbsimError(
                f"{type(self).__name__} needs {self.referee_hint} object in the description "
                "(placed after the robots): it hands out the rewards and runs the episodes"
            )
        self.referee: EpisodeReferee = referee
        referee.add_listener(self)
        self.settings: LearnerSettings = read_settings(self.options, type(self).__name__,
                                                       self.DEFAULT_ALPHA)
        self.adapter = self.make_adapter()
        self.agent = self.obtain_agent()
        self._gamma = self.agent.gamma
        self._k = self.settings.decision_interval
        self._episode: int | None = None
        self.action = 0
        self._acc = 0.0
        self._disc = 1.0
        self._since = 0

    def metadata(self) -> dict[str, Any]:
        """What is saved with the weights and must match when they are loaded."""
        return {
            "scenario": self.scenario,
            "state": list(self.adapter.space.names),
            "actions_deg": list(self.adapter.actions_deg),
            "tbsim_version": tbsim.__version__,
        }

    def obtain_agent(self) -> Any:
        """The agent this controller acts with. Override to supply your own (the Gymnasium
        environments do); the default reuses the run's learner (see :mod:`.store`) or builds one."""
        s = self.settings
        name = s.learner or f"{type(self).__name__}@{self.robot.id}"
        self.learner_name = name
        signature = {**s.signature(), "scenario": self.scenario,
                     "actions_deg": list(self.adapter.actions_deg)}
        stored = store.get(self.context, name)
        if stored is not None and stored.signature == signature:
            agent = stored.agent
        else:
            agent = self._load_agent(s.load_weights) if s.load_weights else self.new_agent(s)
            store.put(self.context, name, store.StoredLearner(agent, signature, type(self).__name__))
        agent.set_learning(s.learning)
        return agent

    def new_agent(self, s: LearnerSettings) -> Any:
        """A fresh agent exactly as the native path builds it (tile-coder seed stream 1, agent
        seed stream 2 of the control system's seed), so other front ends can reproduce a run."""
        coder = self.adapter.space.coder(s.tilings, s.offsets, derived_seed(self.seed, 1))
        kwargs: dict[str, Any] = dict(
            gamma=s.gamma,
            lam=s.lam,
            epsilon=s.epsilon,
            seed=np.random.SeedSequence([int(self.seed) & _MASK64, 2]),
            zmin=s.zmin,
            bootstrap_on_truncation=s.bootstrap_on_truncation,
        )
        if s.algorithm != "true_online":
            kwargs["traces"] = s.traces
        try:
            return make_agent(s.algorithm, len(self.adapter.actions_deg), None, coder,
                              alpha=s.step_size(), **kwargs)
        except ValueError as exc:
            raise TbsimError(f"{type(self).__name__}: {exc}") from None

    def _load_agent(self, path: str) -> Any:
        meta = self.metadata()
        try:
            return load_agent(path, require={k: meta[k] for k in ("scenario", "state", "actions_deg")})
        except LearningFileError as exc:  # positioned by the loader: the --set or dictionary line
            raise OptionError(f"cannot load these weights: {exc}", "load_weights") from None

    def save_weights(self, path: str) -> None:
        self.agent.save(path, metadata={**self.metadata(), "settings": self.settings.signature()})

    def trial_end(self) -> None:
        if self.settings.save_weights:
            self.save_weights(self.settings.save_weights)

    # -- stepping ----------------------------------------------------------------------------
    def step(self) -> int:
        ref = self.referee
        phase = ref.phase
        if phase == PLAY:
            agent = self.agent
            if self._episode != ref.episode:
                obs = self.observe()
                self.action = agent.start(obs)
                self._episode = ref.episode
                self._acc = 0.0
                self._disc = 1.0
                self._since = 0
                self.episode_started()
            else:
                self._acc += self._disc * ref.last_reward
                self._disc *= self._gamma
                self._since += 1
                obs = self.observe()
                if self._since >= self._k:
                    if self._k == 1:
                        self.action = agent.step(self._acc, obs)
                    else:
                        self.action = agent.step(self._acc, obs, discount=self._disc)
                    self._acc = 0.0
                    self._disc = 1.0
                    self._since = 0
            self.act()
            return OK
        if phase == FINISHED:
            self.hold()
            return DONE
        self.warmup()
        return OK

    def episode_end(self, referee: EpisodeReferee, reward: float, truncated: bool) -> None:
        """Called by the referee after the physics of an episode's last step."""
        if self._episode != referee.episode:
            return
        total = self._acc + self._disc * reward
        agent = self.agent
        if truncated:
            obs = self.observe(advance=False)
            if self._k == 1:
                agent.end(total, observation=obs)
            else:
                agent.end(total, observation=obs, discount=self._disc * self._gamma)
        else:
            agent.end(total)
        self._episode = None
