"""The TBSim kernel: fixed-step loop, trials, timeout, and the control-system lifecycle (spec §3).

One step, in this order: every control system's ``step()`` (file order), then every object's
``step(dt_ms, world)`` (file order), then the end-of-trial test (made *before* time advances):
``timeout > 0 and sim_time >= timeout`` or every control system returned DONE in this step. So a
600,000 ms game at 50 ms steps has 12,001 steps. Later trials rebuild the world from scratch with
the seed counter continuing, and start at kernel time Δ, so they have one step fewer.
"""

from __future__ import annotations

import os
from collections.abc import Callable, Mapping, Sequence
from typing import TYPE_CHECKING, Any, NamedTuple

from tbsim import jmath
from tbsim.errors import SourcePos, TbsimError
from tbsim.kernel.context import RunContext
from tbsim.kernel.control import DONE, ERROR, OK
from tbsim.kernel.loader import build_world, controller_error, positioned
from tbsim.kernel.results import RunResult, TrialResult
from tbsim.kernel.world import World
from tbsim.plugins.registry import Registry

if TYPE_CHECKING:
    from tbsim.dsc.model import Scene

#: The range of a Java long: what TeamBots' seed is.
JAVA_LONG_MIN = -(1 << 63)
JAVA_LONG_MAX = (1 << 63) - 1

#: The math mode used when none is asked for (see README, "Exact and fast math").
DEFAULT_MATH = "exact"


class BadStepStatus(ValueError):
    """A control system's step() returned something other than OK, ERROR or DONE."""

    def __init__(self, status: object) -> None:
        super().__init__(f"step() returned {_short_repr(status)}; it must return OK (0), ERROR (1) or DONE (2)")


class StepPosition(NamedTuple):
    """Where a run was when something outside the kernel stopped it (Ctrl-C, ``--wall-limit``):
    set as ``exc.tbsim_position`` on the exception, since a compiled kernel's frames keep no locals."""

    steps: int
    #: simulated time (ms) of the step that was running
    sim_time: int
    #: the control system whose step() was running, or None (between them, or in the physics)
    controller: Any


def _short_repr(value: object) -> str:
    try:
        text = repr(value)
    except Exception:  # a team's object whose repr fails
        text = f"<a {type(value).__name__}>"
    return text if len(text) <= 60 else text[:57] + "..."


class Kernel:
    """Runs a scene: ``Kernel(scene).run()`` plays every trial and returns a :class:`RunResult`;
    ``kernel.step()`` runs one step (building the first trial's world if none is built yet).

    ``scene`` is a parsed :class:`~tbsim.dsc.Scene` or a .dsc path. ``seed``, ``timeout``,
    ``trials`` override the scene's settings; ``options`` are extra string options every control
    system sees (after the scene's ``dictionary``); ``paths`` are directories whose modules may
    provide control systems (``--path``), used when no ``registry`` is given. ``context`` is the
    run's :class:`RunContext` (a fresh one by default: two kernels never share state).
    """

    def __init__(
        self,
        scene: "Scene | str | os.PathLike[str]",
        *,
        registry: Registry | None = None,
        math: str = DEFAULT_MATH,
        seed: int | None = None,
        timeout: int | None = None,
        trials: int | None = None,
        options: Mapping[str, str] | None = None,
        plugin_manager: Any = None,
        context: RunContext | None = None,
        paths: Sequence[str] = (),
    ) -> None:
        if math not in jmath.MODES:
            raise TbsimError(f"unknown math mode {math!r}; choose one of {', '.join(jmath.MODES)}")
        if isinstance(scene, (str, os.PathLike)):
            from tbsim import dsc

            scene = dsc.load(scene)
        if registry is None:
            from tbsim.plugins import build_registry

            registry = build_registry(plugin_manager, paths=paths)
        self.scene = scene
        self.registry = registry
        self.pm = plugin_manager or getattr(registry, "plugin_manager", None)
        if self.pm is None:  # a registry filled by hand: the domains' hooks still apply
            from tbsim.plugins import make_plugin_manager

            self.pm = make_plugin_manager()
        self.math = math
        s = scene.settings
        self.seed = s.seed if seed is None else int(seed)
        self.timeout = s.timeout if timeout is None else int(timeout)
        self._timeout_given = timeout is not None
        if seed is not None and not JAVA_LONG_MIN <= int(seed) <= JAVA_LONG_MAX:
            raise TbsimError(
                f"seed {int(seed)} is out of range: a seed is a Java long, from {JAVA_LONG_MIN}"
                f" to {JAVA_LONG_MAX} (a larger one would silently wrap)"
            )
        if trials is not None and int(trials) < 0:  # as `trials -1` in a file
            raise TbsimError(f"--trials {int(trials)}: the number of trials must not be negative")
        self.timestep = int(s.timestep)
        n = s.trials if trials is None else int(trials)
        self.trials = max(1, n)
        self.options = dict(options or {})
        if self.timestep <= 0:
            pos = scene.settings_pos("timestep") if hasattr(scene, "settings_pos") else None
            raise TbsimError(
                f"timestep is {self.timestep} ms: it must be positive "
                "(TeamBots would loop forever without advancing time)",
                pos, scene.source_line(pos) if pos is not None else None,
            )
        if seed is None:
            self._next_seed = -1
            self._seed_resets = dict(getattr(scene, "seed_statements", ()) or ())
        else:  # as if the file began with `seed N` and had no other seed statement
            self._next_seed = self.seed
            self._seed_resets = {}
        self.world: World | None = None
        #: whether a trial's world is built and its trial_end() not yet called
        self.in_trial = False
        self._trial_over = False
        self.trial = -1
        #: kernel time (ms) of the last step run (of the next one before the first)
        self.sim_time = 0
        self._t_next = 0
        self.steps = 0
        self.result = RunResult(scene.path, self.seed, math)
        #: what this run owns: math mode, learners, shared (static) state, seeded streams
        self.context = context if context is not None else RunContext(math=math, seed=self.seed)

    # -- lifecycle -------------------------------------------------------------------------
    def _hook(self, name: str, **kwargs: Any) -> None:
        if self.pm is not None:
            getattr(self.pm.hook, name)(**kwargs)

    def start_trial(self) -> World:
        """Build the world for the next trial and call every control system's trial_start()."""
        self.context.activate()
        self.trial += 1
        resets = self._seed_resets if self.trial == 0 else None  # `seed` is read on the first load only
        world, self._next_seed = build_world(
            self.scene, self.registry, self._next_seed, self.options, resets, context=self.context,
            hooks=self.pm.hook,
        )
        self.world = world
        self.in_trial = True
        self._trial_over = False
        # kernel time of the next step: 0 in the first trial, Δ in later ones (spec §3.5)
        self._t_next = 0 if self.trial == 0 else self.timestep
        self.sim_time = self._t_next
        self.steps = 0
        if self.trial == 0:
            self._hook("tbsim_scene_loaded", scene=self.scene, kernel=self)
        for c in world.controllers:
            self._call(c, "trial_start")
        self._hook("tbsim_trial_start", kernel=self, trial=self.trial)
        return world

    def end_trial(self) -> TrialResult:
        """Call trial_end() on every control system and record the trial's result."""
        world = self.world
        assert world is not None
        for c in world.controllers:
            self._call(c, "trial_end")
        report: dict[str, Any] = {}
        for obj in world.objects:
            rep = getattr(obj, "report", None)
            if rep is not None:
                for k, v in rep().items():
                    report.setdefault(k, v)
        result = TrialResult(self.trial, self.steps, self.sim_time, report)
        self.result.trials.append(result)
        self.in_trial = False
        self._hook("tbsim_trial_end", kernel=self, trial=self.trial, result=result)
        return result

    def quit(self) -> None:
        if self.world is not None:
            for c in self.world.controllers:
                self._call(c, "quit")

    def _call(self, c: Any, method: str) -> Any:
        try:
            return getattr(c, method)()
        except TbsimError as exc:  # a user error the team found (a bad option): exit 2, positioned
            raise positioned(exc, self.scene, self.options) from None
        except (Exception, SystemExit) as exc:  # a team's sys.exit() is its failure, not tbsim's exit
            raise self._controller_error(c, exc, method) from exc

    def _controller_error(self, c: Any, exc: BaseException, where: str) -> TbsimError:
        robot = c.robot
        at = f" at step {self.steps} (t = {self.sim_time} ms)"
        return controller_error(self.scene.entities[robot.id], robot.id, exc, where, at)

    def _no_timeout_error(self) -> TbsimError:
        """Why a headless run cannot start without a positive timeout, at the cause."""
        if self._timeout_given:
            return TbsimError(f"--timeout {self.timeout}: must be positive, or the run would never end")
        pos = self.scene.settings_pos("timeout") if hasattr(self.scene, "settings_pos") else None
        if pos is not None:
            return TbsimError(
                f"timeout {self.timeout}: a timeout that is not positive means no end, so a headless"
                " run would never end (TeamBots would run forever); pass --timeout MS",
                pos, self.scene.source_line(pos),
            )
        return TbsimError(
            "the scene sets no timeout, so a headless run would never end "
            "(TeamBots would run forever); add a timeout statement or pass --timeout MS",
            SourcePos(str(self.scene.path), 1, 1),
        )

    # -- stepping --------------------------------------------------------------------------
    def run_trial(self, max_steps: int | None = None, on_step: Callable[["Kernel"], None] | None = None) -> bool:
        """Step the current trial until it ends (True) or ``max_steps`` steps ran (False)."""
        world = self.world
        assert world is not None
        self.context.activate()
        ctrls = world.controllers
        movers = world.movers
        dt = self.timestep
        timeout = self.timeout
        t = self._t_next
        steps = self.steps
        limit = -1 if max_steps is None else steps + max_steps
        step_hook = None
        if self.pm is not None and self.pm.hook.tbsim_step_end.get_hookimpls():
            step_hook = self.pm.hook.tbsim_step_end
        c = None
        ended = False
        try:
            while steps != limit:
                world.sim_time = t
                done = True
                for c in ctrls:
                    status = c.step()
                    if status != DONE:
                        done = False
                        if status != OK and status != ERROR:
                            raise BadStepStatus(status)
                c = None
                for o in movers:
                    o.step(dt, world)
                steps += 1
                if step_hook is not None or on_step is not None:
                    self.steps = steps
                    self.sim_time = t
                    if step_hook is not None:
                        step_hook(kernel=self)
                    if on_step is not None:
                        on_step(self)
                if (timeout > 0 and t >= timeout) or done:
                    ended = True
                    break
                t += dt
        except TbsimError:
            raise
        except BaseException as exc:
            self.steps = steps
            self.sim_time = t
            self._t_next = t + dt
            if not isinstance(exc, (Exception, SystemExit)):  # Ctrl-C, --wall-limit's stop
                exc.tbsim_position = StepPosition(steps, t, c)  # type: ignore[attr-defined]
            elif c is not None:
                raise self._controller_error(c, exc, "step") from exc
            raise
        self.steps = steps
        if ended:
            self.sim_time = t
        else:
            self.sim_time = t - dt if steps else t
        self._t_next = t
        self._trial_over = ended
        return ended

    def step(self) -> bool:
        """Run one step of the current trial (starting the next trial first if none is in
        progress); True if that step ended the trial."""
        if not self.in_trial:
            self.start_trial()
        return self.run_trial(max_steps=1)

    def run(
        self,
        on_step: Callable[["Kernel"], None] | None = None,
        on_trial_start: Callable[["Kernel"], None] | None = None,
        on_trial_done: Callable[["Kernel"], None] | None = None,
    ) -> RunResult:
        """Play every trial to its end (first the one in progress, if :meth:`step` began one)
        and return the results.

        The callbacks are for front ends that follow a run (frame writers, recorders): after a
        trial's world is built, after every step, and after its last step (before trial_end()).
        """
        if self.timeout <= 0:
            raise self._no_timeout_error()
        try:
            while self.in_trial or self.trial + 1 < self.trials:
                if not self.in_trial:
                    self.start_trial()
                    if on_trial_start is not None:
                        on_trial_start(self)
                if not self._trial_over:
                    self.run_trial(on_step=on_step)
                if on_trial_done is not None:
                    on_trial_done(self)
                self.end_trial()
        finally:
            self.quit()
        return self.result
