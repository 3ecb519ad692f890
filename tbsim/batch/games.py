"""Play games from RunSpecs, in parallel, and turn them into GameResults (the Python API).

From a notebook::

    from tbsim.batch import RunSpec, run_games

    specs = [RunSpec("descriptions/robocup.dsc", seed=s, west="BasicTeam", east="SchemaDemo")
             for s in range(1, 11)]
    for r in run_games(specs, jobs=2):
        print(r.seed, r.west_score, r.east_score, r.status)

Everything that can be checked before a game starts (the file, the team names, the timeout, the
math mode) is checked by :func:`prepare` in the calling process and raised as a TbsimError, so a
typo fails at once instead of giving thirty failed rows. What happens inside a game (a team
raising, a runaway past the wall limit, a crashed worker) is a row with status ``failed`` or
``timeout`` and the batch goes on. A game a dask/ray cluster lost (status ``lost``: a worker or
the scheduler failed, or the cluster's environment lacks tbsim) says nothing about the game:
``tbsim batch`` does not record it, so the next run of the command retries it.
"""

from __future__ import annotations

import dataclasses
import os
import re
from collections.abc import Iterable, Iterator, Sequence
from dataclasses import dataclass
from typing import Any

from tbsim.batch.executors import run_tasks
from tbsim.batch.specs import GameResult, RunSpec, team_names, with_teams
from tbsim.errors import TbsimError


class GameError(TbsimError):
    """A game that could not be played to its end; its text is one line, fit for a CSV cell."""

    def format(self) -> str:
        return self.message


@dataclass(frozen=True)
class PreparedRun:
    """A RunSpec checked in the parent, with what its row needs even if the game fails."""

    spec: RunSpec
    west_team: str
    east_team: str
    seed: int
    timeout: int

    def row(self, index: int, status: str, **fields: Any) -> GameResult:
        s = self.spec
        return GameResult(index=index, file=s.label, seed=self.seed, west_team=self.west_team,
                          east_team=self.east_team, options=s.options_text(), math=s.math,
                          timeout=self.timeout, status=status, **fields)


# -- in the worker -----------------------------------------------------------------------------

def _one_line_error(exc: TbsimError) -> str:
    """``FILE:LINE:COL: message [team_file.py:N]`` for the row, without excerpt and caret."""
    text = f"{exc.pos}: {exc.message}" if exc.pos else exc.message
    team_tb = getattr(exc, "team_traceback", "")
    frames = re.findall(r'File "([^"]+)", line (\d+)', team_tb or "")
    if frames:
        file, line = frames[-1]
        text += f" [{os.path.basename(file)}:{line}]"
    return " ".join(text.split())


def play(spec: RunSpec) -> dict[str, Any]:
    """Play one game to its end (worker side); a TbsimError becomes a one-line GameError.

    The score and goals come from the domains' ``tbsim_game_result`` hooks (soccer sums its
    trials' scores); a game of a domain with no score leaves them empty.
    """
    from tbsim import dsc
    from tbsim.kernel import Kernel
    from tbsim.plugins import build_registry, make_plugin_manager

    try:
        base = spec.scene if spec.scene is not None else dsc.load(spec.file)
        scene = with_teams(base, spec.west, spec.east)
        pm = make_plugin_manager()
        registry = build_registry(pm, paths=spec.paths)
        kernel = Kernel(scene, registry=registry, plugin_manager=pm, math=spec.math,
                        seed=spec.seed, timeout=spec.timeout, options=dict(spec.options))
        if spec.record is not None:
            from tbsim.render.replay import ReplayRecorder

            result = ReplayRecorder(kernel, spec.record).run()
        else:
            result = kernel.run()
    except TbsimError as exc:
        raise GameError(_one_line_error(exc)) from None
    fields: dict[str, Any] = {}
    for part in reversed(pm.hook.tbsim_game_result(reports=[t.report for t in result.trials])):
        for key, value in part.items():
            fields.setdefault(key, value)
    return {"west": fields.get("west_score"), "east": fields.get("east_score"),
            "steps": sum(t.steps for t in result.trials),
            "sim_time_ms": sum(t.sim_time_ms for t in result.trials),
            "goals": tuple(tuple(int(v) for v in g) for g in fields.get("goals", ()))}


# -- in the parent -----------------------------------------------------------------------------

def prepare(specs: Iterable[RunSpec], *, warn: Any = None) -> list[PreparedRun]:
    """Load each distinct scene once, apply the team changes, check names/timeout/math.

    ``warn`` (a callable) receives each .dsc warning once; the returned specs carry the loaded
    scene so that workers do not parse the file again.
    """
    from tbsim import dsc, jmath
    from tbsim.errors import raise_all
    from tbsim.kernel.loader import unresolved_classes
    from tbsim.kernel.option_check import check_options
    from tbsim.plugins import build_registry, make_plugin_manager

    scenes: dict[str, Any] = {}
    registries: dict[tuple[str, ...], Any] = {}
    checked: set[tuple[Any, ...]] = set()
    told: set[str] = set()  # option warnings, each once
    out = []
    for spec in specs:
        if spec.math not in jmath.MODES:
            raise TbsimError(f"unknown math mode {spec.math!r}; choose one of {', '.join(jmath.MODES)}")
        base = spec.scene
        if base is None:
            assert spec.file is not None
            if spec.file not in scenes:
                scenes[spec.file] = dsc.load(spec.file)
                for w in scenes[spec.file].warnings if warn else ():
                    warn(w)
            base = scenes[spec.file]
        scene = with_teams(base, spec.west, spec.east)
        if spec.paths not in registries:
            registries[spec.paths] = build_registry(make_plugin_manager(), paths=spec.paths)
        registry = registries[spec.paths]
        key = (spec.paths, id(base), spec.west, spec.east, spec.options)
        if key not in checked:  # every class, as `tbsim run` checks them, before any game plays
            for side, name in (("west", spec.west), ("east", spec.east)):
                if name:  # a name given by --west/--east is reported there, not at a robot line
                    try:
                        registry.resolve("control", name, None)
                    except TbsimError as exc:
                        raise TbsimError(f"--{side} {name}: {exc.message}") from None
            raise_all(unresolved_classes(scene, registry))
            report = check_options(scene, registry, dict(spec.options))
            for w in report.warnings if warn else ():
                if w.message not in told:
                    told.add(w.message)
                    warn(w)
            raise_all(report.errors)
            checked.add(key)
        timeout = scene.settings.timeout if spec.timeout is None else int(spec.timeout)
        if timeout <= 0:
            raise TbsimError(f"{spec.label}: the scene sets no timeout, so its games would never end; "
                             "pass --timeout MS")
        seed = scene.settings.seed if spec.seed is None else int(spec.seed)
        west_team, east_team = team_names(scene)
        out.append(PreparedRun(dataclasses.replace(spec, scene=base), west_team, east_team, seed, timeout))
    return out


def run_prepared(
    runs: Sequence[tuple[int, PreparedRun]],
    *,
    jobs: int | None = None,
    backend: str = "process",
    address: str | None = None,
    wall_limit: float | None = None,
) -> Iterator[GameResult]:
    """Play ``(index, run)`` pairs; yield a GameResult per run as each finishes."""
    outcomes = run_tasks(play, [run.spec for _, run in runs], jobs=jobs, backend=backend,
                         address=address, wall_limit=wall_limit)
    for outcome in outcomes:
        index, run = runs[outcome.index]
        if outcome.ok:
            r = outcome.result
            yield run.row(index, "ok", west_score=r["west"], east_score=r["east"], steps=r["steps"],
                          sim_time_ms=r["sim_time_ms"], wall_s=outcome.wall_s, goals=r["goals"])
        else:
            status = outcome.status
            yield run.row(index, status, wall_s=outcome.wall_s, error=" ".join(outcome.error.split()))


def run_games(
    specs: Iterable[RunSpec],
    *,
    jobs: int | None = None,
    backend: str = "process",
    address: str | None = None,
    wall_limit: float | None = None,
) -> Iterator[GameResult]:
    """Play every spec; yield GameResults as games finish (``.index`` is the spec's position).

    Checks happen before the first game starts (see :func:`prepare`). Sort by ``index`` for
    the specs' order: the rows themselves do not depend on ``jobs`` or ``backend``.
    """
    prepared = prepare(specs)
    return run_prepared(list(enumerate(prepared)), jobs=jobs, backend=backend, address=address,
                        wall_limit=wall_limit)
