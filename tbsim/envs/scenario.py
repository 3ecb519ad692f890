"""Gymnasium environments for the learning scenarios of Leng & Lim (2011) (spec §6.3).

:class:`LearningScenarioEnv` turns any .dsc that has an episode referee
(:mod:`tbsim.scenarios`) and one native learning controller into a ``gymnasium.Env``;
:class:`ShootingEnv` and :class:`InterceptionEnv` are it with the shipped scenario files.

How it stays the native scenario. The learning robot keeps its native controller class, only
subclassed so that its agent is the environment
(:func:`tbsim.envs.external.external_learner_class`):

* observations are that controller's own ``observe()`` — the paper's four state variables from
  the scenario's adapter, clipped to the tile coder's ranges;
* a discrete action is carried out by the controller's own behaviour (the shooter's
  aim-and-kick, the interceptor's steering at full speed);
* rewards, episode ends, start states, kick noise and resets are the referee's;
* episode ``e`` of kernel seed ``s`` is episode ``e`` of ``tbsim learn`` with run seed ``s``.

Seeding. ``reset(seed=s)`` builds the kernel with seed ``s`` (the native run's seed) and plays
its episodes 0, 1, 2, … on the following ``reset()`` calls. Same seed ⇒ same episodes, and the
same actions give the same observations and rewards. A reset before the end of an episode (a
``TimeLimit`` truncation, or the user's) abandons it and places the next episode in the same world
(:meth:`EpisodeReferee.skip_to_next_episode`): the episode a native run resumed there plays,
bit-identical to rebuilding the world (tested). Options given to ``reset`` still rebuild the world,
since the scenario reads them when it is built.

Time limit. Built directly, the environment truncates at ``max_steps`` decisions through the
referee (the scenario's own rule: 200 for shooting, 600 for interception). The registered ids
pass ``max_steps=None`` and leave the cap to Gymnasium's ``TimeLimit`` (``max_episode_steps``),
so there is exactly one truncation either way.

``info``: ``event`` (``"goal"``, ``"miss"``, ``"intercept"`` or None), the referee's
``outcome`` (``saved``, ``wide``, ``timeout``, ...), ``episode_index`` and ``episode_seed`` (a
``numpy.uint64``, so vector environments can batch it),
``sim_time`` (ms), ``steps`` (decisions so far), ``sim_steps`` and ``discount`` (this step),
``raw_observation`` (the four state variables before clipping, from the controller's
``raw_observation()``: the observation is them clipped to the space's bounds), and
``episode_return`` at an episode's end. The key ``episode`` is left free for Gymnasium's
``RecordEpisodeStatistics`` and Stable-Baselines3's ``Monitor``.

Decision interval ``k`` (SMDP, spec §1.3): one ``step`` runs ``k`` simulation steps (fewer at
an episode end) and returns the rewards discounted by ``gamma`` (the scenario's, 0.93 unless
given); ``info["discount"]`` is ``gamma**steps``, the factor an SMDP learner bootstraps with.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from math import pi
from typing import Any, ClassVar

import gymnasium as gym
import numpy as np
from gymnasium import spaces

from tbsim.envs.external import Command
from tbsim.envs.rendering import (
    RENDER_FPS,
    RENDER_MODES,
    check_render_mode,
    render_frame,
)
from tbsim.envs.session import (
    KernelSession,
    external_learner_name,
    load_scene,
    option_strings,
    resolve_control,
    with_control,
)
from tbsim.errors import TbsimError

__all__ = ["SCENARIO_DEFAULT", "InterceptionEnv", "LearningScenarioEnv", "ShootingEnv"]

#: ``max_steps`` default: the scenario's own cap (the .dsc ``max_steps``, else the referee's)
SCENARIO_DEFAULT = "scenario"
#: referee cap when the environment leaves truncation to a TimeLimit wrapper
NO_CAP = 10**9
#: options a native run reads that make no sense for an environment
_DROPPED = ("save_weights", "load_weights", "learner", "episodes", "first_episode")


def _learning_robot(scene: Any, paths: Sequence[str]) -> tuple[int, str, type]:
    """(entity index, control name, class) of the scene's one native learning controller."""
    from tbsim.controllers.learning.base import LearningControlSystem
    from tbsim.dsc import RobotEntity

    found = []
    for index, e in enumerate(scene.entities):
        if isinstance(e, RobotEntity):
            cls = resolve_control(e.control_class, paths)
            if isinstance(cls, type) and issubclass(cls, LearningControlSystem):
                found.append((index, e.control_class, cls))
    if len(found) != 1:
        raise TbsimError(f"{scene.path}: a learning-scenario environment needs exactly one "
                         f"learning controller (LearningShooter, LearningInterceptor, ...); "
                         f"the scene has {len(found)}")
    return found[0]


class LearningScenarioEnv(gym.Env):
    """One learning robot in a learning scenario (a .dsc with an episode referee).

    ``continuous=False``: ``Discrete(n)``, the scenario's action set. ``continuous=True``:
    ``Box([-1, 0(, -1)], [1, 1(, 1)])`` = ``[heading, speed]`` (plus ``kick`` for shooting):
    ``heading × π`` is the steering heading relative to the bearing robot → ball (0 drives at
    the ball; the interception set is ``{(δ_k/π, 1)}``), ``speed`` a fraction of 0.3 m/s, and
    ``kick`` > 0 kicks when the ball is in the kicker. ``options`` are scenario/learner options
    as with ``--set`` (``goalie=patrol``, ``randomise_launch=true``, ...); ``reset(options=...)``
    takes the same keys for one episode.
    ``paths``: directories of team modules, as ``tbsim run --path``.
    """

    metadata: ClassVar[dict[str, Any]] = {"render_modes": RENDER_MODES, "render_fps": RENDER_FPS}
    default_scene = ""

    def __init__(self, scene: Any = None, *, continuous: bool = False,
                 max_steps: int | str | None = SCENARIO_DEFAULT, decision_interval: int = 1,
                 gamma: float | None = None, options: Mapping[str, Any] | None = None,
                 math: str = "exact", paths: Sequence[str] = (),
                 render_mode: str | None = None, render_width: int = 480) -> None:
        check_render_mode(render_mode)
        self.render_mode = render_mode
        self.render_width = int(render_width)
        self.continuous = bool(continuous)
        self.paths = tuple(paths)
        self.math = math
        if int(decision_interval) < 1:
            raise ValueError("decision_interval must be at least 1")
        self.decision_interval = int(decision_interval)
        scene = load_scene(scene if scene is not None else self.default_scene)
        index, native_name, native = _learning_robot(scene, self.paths)
        self.robot_index = index
        self.native_class = native
        self.scene = scene
        self._scene = with_control(scene, {index: external_learner_name(native_name, self.paths)})
        opts = {k: v for k, v in option_strings(options).items() if k not in _DROPPED}
        if gamma is not None:
            opts["gamma"] = str(float(gamma))
        opts["decision_interval"] = str(self.decision_interval)
        opts["episodes"] = "0"  # unlimited: the environment decides when to stop
        if max_steps is None:
            opts["max_steps"] = str(NO_CAP)
        elif max_steps != SCENARIO_DEFAULT:  # else the .dsc's max_steps (or --set's) stands
            if int(max_steps) < 1:
                raise ValueError("max_steps must be at least 1 (or None for no cap)")
            opts["max_steps"] = str(int(max_steps))
        self._options = opts
        self._kick = native.scenario != "interception"
        # a probe build fixes the spaces (and checks the options) before any reset
        probe = self._build(0, 0, None)
        ctrl = probe.controller_of(index)
        space = ctrl.adapter.space
        self.state_names = tuple(space.names)
        self.actions_deg = tuple(ctrl.adapter.actions_deg)
        cap = int(probe.referee.max_steps)
        self.max_steps = None if cap >= NO_CAP else cap
        self.gamma = float(ctrl.settings.gamma)
        self.scenario = probe.referee.scenario
        probe.close()
        self.observation_space = spaces.Box(np.array(space.lows, dtype=np.float64),
                                            np.array(space.highs, dtype=np.float64),
                                            dtype=np.float64)
        if self.continuous:
            lo = [-1.0, 0.0] + ([-1.0] if self._kick else [])
            hi = [1.0, 1.0] + ([1.0] if self._kick else [])
            self.action_space = spaces.Box(np.array(lo, dtype=np.float32),
                                           np.array(hi, dtype=np.float32), dtype=np.float32)
        else:
            self.action_space = spaces.Discrete(len(self.actions_deg))
        self._session: KernelSession | None = None
        self._kernel_seed = 0
        self._episode_options: dict[str, str] = {}
        self._fresh = False
        self._done = True
        self._ended: tuple[Any, ...] | None = None
        self._episode_steps = 0

    # -- building ----------------------------------------------------------------------------
    def _build(self, seed: int, first_episode: int,
               extra: Mapping[str, Any] | None) -> KernelSession:
        opts = dict(self._options)
        opts.update({k: v for k, v in option_strings(extra).items() if k not in _DROPPED})
        opts["first_episode"] = str(first_episode)
        session = KernelSession(self._scene, seed=seed, options=opts, math=self.math, timeout=0,
                                paths=self.paths)
        from tbsim.scenarios import find_referee

        referee = find_referee(session.world)
        if referee is None:
            raise TbsimError(f"{self.scene.path}: not a learning scenario (no episode referee)")
        session.referee = referee  # type: ignore[attr-defined]
        session.controller = session.controller_of(self.robot_index)  # type: ignore[attr-defined]
        session.controller.command_relative = True
        return session

    def _start_session(self, first_episode: int, extra: Mapping[str, Any] | None) -> None:
        if self._session is not None:
            self._session.close()
        session = self._build(self._kernel_seed, first_episode, extra)
        session.referee.add_observer(self._on_episode_end)
        self._session = session
        self._episode_options = option_strings(extra)

    def _on_episode_end(self, record: Any) -> None:
        """The referee ended an episode: remember how, and the state it ended in (observed before
        the referee places the next episode)."""
        s = self._session
        assert s is not None
        ctrl = s.controller
        self._ended = (record, record.last_reward, ctrl.observe(advance=False),
                       ctrl.raw_observation())

    # -- the Gymnasium API ---------------------------------------------------------------------
    def reset(self, *, seed: int | None = None,
              options: dict[str, Any] | None = None) -> tuple[np.ndarray, dict[str, Any]]:
        super().reset(seed=seed)
        extra = option_strings(options)
        if seed is not None:
            self._kernel_seed = int(seed)
            self._start_session(0, extra)
        elif self._session is None:
            self._kernel_seed = int(self.np_random.integers(0, 2**31 - 1))
            self._start_session(0, extra)
        elif extra != self._episode_options:  # options are read when the world is built
            # after a natural end the referee has already placed the next episode: start there;
            # mid-episode, abandon the current one
            nxt = self._session.referee.episode + (0 if self._done else 1)
            self._start_session(nxt, extra)
        elif not self._fresh:  # mid-episode (a TimeLimit truncation, or the user's reset)
            self._session.referee.skip_to_next_episode()
        s = self._session
        assert s is not None
        ctrl = s.controller
        ctrl.command = None
        from tbsim.scenarios.referee import PLAY

        while s.referee.phase != PLAY:  # warm-up steps (interception's launch step)
            if s.step():
                raise TbsimError("the kernel trial ended during an episode's warm-up")
        self._fresh = False
        self._done = False
        self._ended = None
        self._episode_steps = 0
        obs = np.array(ctrl.observe(advance=False), dtype=np.float64)
        info = self._info(None)
        info["raw_observation"] = np.array(ctrl.raw_observation(), dtype=np.float64)
        return obs, info

    def step(self, action: Any) -> tuple[np.ndarray, float, bool, bool, dict[str, Any]]:
        if self._done or self._session is None:
            raise TbsimError("the episode is over: call reset() before step()")
        s = self._session
        ctrl = s.controller
        if self.continuous:
            a = np.asarray(action, dtype=np.float64).reshape(-1)
            heading = min(1.0, max(-1.0, float(a[0]))) * pi
            speed = min(1.0, max(0.0, float(a[1])))
            kick = bool(self._kick and a[2] > 0.0)
            ctrl.command = Command(heading, speed, kick)
            ctrl.agent.pending = 0
        else:
            ctrl.agent.pending = int(action)
        referee = s.referee
        gamma = self.gamma
        acc = 0.0
        disc = 1.0
        steps = 0
        for _ in range(self.decision_interval):
            if s.step():
                raise TbsimError("the kernel trial ended during an episode")
            steps += 1
            if self._ended is not None:
                break
            acc += disc * referee.last_reward
            disc *= gamma
        self._episode_steps += 1
        ended = self._ended
        if ended is not None:
            record, last, obs_list, raw = ended
            acc += disc * last
            disc *= gamma
            terminated = bool(record.terminal)
            truncated = not terminated
            self._done = True
            self._fresh = True
            info = self._info(record)
        else:
            obs_list = ctrl.observe(advance=False)
            raw = ctrl.raw_observation()
            terminated = truncated = False
            info = self._info(None)
        info["raw_observation"] = np.array(raw, dtype=np.float64)
        info["sim_steps"] = steps
        info["discount"] = disc
        return np.array(obs_list, dtype=np.float64), float(acc), terminated, truncated, info

    def _info(self, record: Any) -> dict[str, Any]:
        s = self._session
        assert s is not None
        referee = s.referee
        if record is None:
            return {"episode_index": referee.episode,
                    "episode_seed": np.uint64(referee.current_seed),
                    "sim_time": s.sim_time, "steps": self._episode_steps, "event": None,
                    "outcome": None}
        outcome = record.outcome
        if not record.terminal:
            event = None
        elif outcome == "intercept" or (outcome == "goal" and self.scenario != "interception"):
            event = outcome
        else:
            event = "miss"
        return {"episode_index": record.episode, "episode_seed": np.uint64(record.episode_seed),
                "sim_time": s.sim_time, "steps": self._episode_steps, "event": event,
                "outcome": outcome, "episode_return": record.reward}

    def render(self) -> np.ndarray | None:
        if self.render_mode is None:
            gym.logger.warn("render() without a render_mode: make the environment with "
                            "render_mode='rgb_array'")
            return None
        s = self._session
        if s is None:
            raise TbsimError("render() before reset(): there is no world to draw yet")
        return render_frame(s.world, self.scene, s.sim_time, self.render_width)

    def close(self) -> None:
        if self._session is not None:
            self._session.close()
            self._session = None
        self._done = True

    # -- extras ----------------------------------------------------------------------------------
    @property
    def world(self) -> Any:
        """The current kernel world (objects, robots, ball), for inspection."""
        return None if self._session is None else self._session.world

    @property
    def controller(self) -> Any:
        """The learning robot's (external) native controller."""
        return None if self._session is None else self._session.controller

    @property
    def kernel_seed(self) -> int:
        return self._kernel_seed

    def make_agent(self, seed: int | None = None) -> Any:
        """A fresh :mod:`tbsim.learning` agent exactly as the native controller builds it for
        kernel seed ``seed`` (default: the current one) — same tile offsets and exploration
        seed, the scenario's α, γ, λ, ε and traces. Trained through this environment from
        ``reset(seed=s)`` on, ``make_agent(s)`` reproduces ``tbsim learn`` with run seed ``s``
        episode for episode."""
        if seed is None and self._session is not None:
            return self._session.controller.make_native_agent()
        probe = self._build(self._kernel_seed if seed is None else int(seed), 0, None)
        try:
            return probe.controller.make_native_agent()
        finally:
            probe.close()


class ShootingEnv(LearningScenarioEnv):
    """Shooting past a goalie (``descriptions/shooting.dsc``): 4 state variables, 19 kicks.

    Observation ``Box([0, 0, −π/2, −π/2], [1.5, 1.5, π/2, π/2])``: distance ball → goal,
    ball → goalie, angle ball → goal, ball → goalie. Action ``k``: kick (−27 + 3k)° off the
    direction ball → goal centre (aim-and-kick). Rewards +100 goal, 0 miss, −1 per step."""

    default_scene = "shooting"


class InterceptionEnv(LearningScenarioEnv):
    """Intercepting a kicked ball (``descriptions/interception.dsc``): 4 variables, 11 headings.

    Observation ``Box([0, −π, 0, −π], [3.2, π, 0.6, π])``: distance ball → player, angle ball →
    player, ball speed, ball heading. Action ``k``: steer bearing(player → ball) + (−75 + 15k)° at
    full speed. Rewards 0 on interception, −0.1 per step."""

    default_scene = "interception"
