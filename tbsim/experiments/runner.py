"""One learning run: a kernel trial of a learning scenario, its episodes written as they finish.

:func:`execute_run` is the unit of work that ``tbsim learn`` and ``tbsim experiment`` hand to the
batch executor (:func:`tbsim.batch.executors.run_tasks`); it is module-level and takes a frozen,
picklable :class:`LearningRunSpec`. Runs are independent: each kernel has its own context (its own learners), and its
kernel seed fixes everything (tile offsets, exploration, episode start states, kick noise).

Resume. With ``checkpoint_every = N`` the learner is saved every N episodes (atomically, with the
number of episodes it has seen in the file's metadata). A run started again finds the checkpoint,
drops the CSV rows after it and continues from the next episode; since an episode depends only on
the learner's state and the episode's seed, the result is identical to an uninterrupted run.
"""

from __future__ import annotations

import os
import time
from collections import Counter
from dataclasses import dataclass, field
from typing import Any

from tbsim.errors import TbsimError
from tbsim.experiments.results import EPISODE_COLUMNS, csv_line, format_number, \
    read_json_object, run_paths, truncate_rows, valid_rows, write_json

__all__ = ["LearningRunSpec", "RunOutcome", "execute_run", "CHUNK_STEPS"]

#: kernel steps per call of run_trial between checks of the referee
CHUNK_STEPS = 2000


@dataclass(frozen=True)
class LearningRunSpec:
    """Everything one run needs (picklable)."""

    scenario: str
    run: int
    seed: int
    episodes: int
    options: tuple[tuple[str, str], ...] = ()
    math: str = "exact"
    #: directory for runs/runNNN.* files; None keeps the rows in memory (returned)
    out_dir: str | None = None
    #: save the learner every N episodes (0: only at the end, if save_weights)
    checkpoint_every: int = 0
    save_weights: bool = True
    #: constant (name, value) columns appended to every row (configuration, for merged tables)
    columns: tuple[tuple[str, str], ...] = ()

    @property
    def header(self) -> tuple[str, ...]:
        return EPISODE_COLUMNS + tuple(k for k, _ in self.columns)


@dataclass(frozen=True)
class RunOutcome:
    run: int
    seed: int
    episodes: int
    resumed_from: int
    new_episodes: int
    steps: int
    wall_s: float
    returns: tuple[float, ...] = field(default=(), repr=False)
    outcomes: tuple[tuple[str, int], ...] = ()
    rows: tuple[tuple[str, ...], ...] | None = field(default=None, repr=False)
    weights: str | None = None


def _checkpoint_episodes(paths: dict[str, str]) -> int:
    """Episodes covered by the saved learner (0 if there is none)."""
    if not os.path.exists(paths["weights"]):
        return 0
    from tbsim.learning import LearningFileError, read_agent_metadata

    try:
        meta = read_agent_metadata(paths["weights"])
    except LearningFileError:
        return 0
    return int(meta.get("metadata", {}).get("episodes_done", 0))


def _learning_controller(world: Any) -> Any:
    from tbsim.controllers.learning.base import LearningControlSystem

    learners = [c for c in world.controllers if isinstance(c, LearningControlSystem)]
    if len(learners) > 1:
        raise TbsimError("a learning run saves and resumes one learner; this scene has "
                         f"{len(learners)} learning controllers")
    return learners[0] if learners else None


def execute_run(spec: LearningRunSpec) -> RunOutcome:
    """Run (or finish) one run; rows go to ``out_dir/runs/runNNN.csv`` or into the outcome."""
    from tbsim import dsc
    from tbsim.kernel import Kernel
    from tbsim.scenarios import find_referee

    t0 = time.perf_counter()
    paths = run_paths(spec.out_dir, spec.run) if spec.out_dir else None
    header = spec.header
    start = 0
    if paths is not None:
        os.makedirs(os.path.dirname(paths["csv"]), exist_ok=True)
        state = (read_json_object(paths["state"], "run state", "delete it to play that run again")
                 if os.path.exists(paths["state"]) else {})
        whole = valid_rows(paths["csv"], header, spec.run)
        if state.get("complete") and state.get("episodes") == spec.episodes and whole == spec.episodes:
            return RunOutcome(spec.run, spec.seed, spec.episodes, spec.episodes, 0, 0, 0.0,
                              weights=paths["weights"] if os.path.exists(paths["weights"]) else None)
        start = min(_checkpoint_episodes(paths), spec.episodes)
        if whole < start:  # rows the checkpoint covers were lost or torn: play the run again
            start = 0
        truncate_rows(paths["csv"], start, header)
    options = dict(spec.options)
    for key in ("save_weights", "load_weights", "episodes", "first_episode"):
        options.pop(key, None)
    options["episodes"] = str(spec.episodes)
    options["first_episode"] = str(start)
    if start > 0:
        assert paths is not None
        options["load_weights"] = paths["weights"]
    scene = dsc.load(spec.scenario)
    kernel = Kernel(scene, seed=spec.seed, timeout=0, trials=1, options=options, math=spec.math)
    world = kernel.start_trial()
    referee = find_referee(world)
    if referee is None:
        raise TbsimError(f"{spec.scenario}: not a learning scenario (it has no episode referee "
                         "object such as tbsim.scenarios.ShootingReferee)")
    controller = _learning_controller(world)
    extra = [v for _, v in spec.columns]
    rows: list[tuple[str, ...]] = []
    returns: list[float] = []
    outcomes: Counter[str] = Counter()
    out = open(paths["csv"], "a", encoding="utf-8") if paths is not None else None

    def save(done: int) -> None:
        if controller is None or paths is None:
            return
        meta = {**controller.metadata(), "settings": controller.settings.signature(),
                "episodes_done": done, "run": spec.run, "seed": spec.seed,
                "scenario_file": os.path.basename(spec.scenario)}
        controller.agent.save(paths["weights"], metadata=meta)

    def on_record(rec: Any) -> None:
        row = (str(spec.run), str(rec.episode), format_number(rec.reward), str(rec.steps),
               rec.outcome, str(spec.seed), str(rec.episode_seed), *extra)
        returns.append(rec.reward)
        outcomes[rec.outcome] += 1
        if out is not None:
            out.write(csv_line(row))
            out.flush()
        else:
            rows.append(row)
        done = rec.episode + 1
        if spec.checkpoint_every and done % spec.checkpoint_every == 0 and done < spec.episodes:
            save(done)

    referee.add_observer(on_record)
    try:
        while not referee.finished:
            ended = kernel.run_trial(max_steps=CHUNK_STEPS)
            if ended and not referee.finished:
                raise TbsimError(f"{spec.scenario}: the trial ended before its episodes did")
        kernel.end_trial()
    finally:
        kernel.quit()
        if out is not None:
            out.close()
    weights = None
    if paths is not None:
        if spec.save_weights or spec.checkpoint_every:
            save(spec.episodes)
            weights = paths["weights"] if controller is not None else None
        write_json(paths["state"], {"episodes": spec.episodes, "complete": True,
                                    "seed": spec.seed, "run": spec.run})
    return RunOutcome(
        spec.run, spec.seed, spec.episodes, start, spec.episodes - start, kernel.steps,
        time.perf_counter() - t0, tuple(returns), tuple(sorted(outcomes.items())),
        tuple(rows) if paths is None else None, weights,
    )
