"""``tbsim learn SCENARIO.dsc``: train a learning controller for R independent runs.

Writes ``DIR/episodes.csv`` (one row per episode: run, episode, reward, steps, outcome, seed,
episode seed, and the configuration), each run's learner (``DIR/runs/runNNN.npz``),
``DIR/manifest.json`` and ``DIR/summary.json``. Run r uses kernel seed S + r, so
``tbsim run SCENARIO --seed S+r --set episodes=N ...`` replays it. Running the same command again
resumes: finished runs are kept, unfinished ones continue from their last checkpoint.
"""

from __future__ import annotations

import argparse
import hashlib
import os
import shutil
import sys
from typing import Any

from tbsim.commands._batch import add_backend, check_backend_args
from tbsim.commands._common import (
    add_file,
    add_jobs,
    add_math,
    add_out,
    add_quiet,
    add_seed,
    add_set,
    check_jobs,
    math_of,
    check_scene_options,
    parse_sets,
)
from tbsim.errors import TbsimError

#: flag -> option key read by the learning controllers
FLAG_OPTIONS = (
    ("algorithm", "algorithm"),
    ("traces", "traces"),
    ("alpha", "alpha"),
    ("gamma", "gamma"),
    ("lam", "lambda"),
    ("epsilon", "epsilon"),
    ("tilings", "tilings"),
    ("decision_interval", "decision_interval"),
)


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "learn", help="train a learning controller (R independent runs, one CSV row per episode)",
        description="Train the learning controller of a learning scenario (e.g. "
                    "descriptions/shooting.dsc) for R independent runs; resumable.")
    add_file(p, "SCENARIO.dsc", "a learning scenario description")
    p.add_argument("--algorithm", choices=("sarsa", "watkins", "naive", "peng", "true-online"),
                   help="TD(λ) control algorithm (default: the scenario's, else sarsa)")
    p.add_argument("--traces", choices=("accumulating", "replacing", "replacing-clear", "none"),
                   help="eligibility traces (default: the scenario's, else replacing)")
    p.add_argument("--alpha", type=float, help="the paper's step size α, summed over the tilings")
    p.add_argument("--gamma", type=float, help="discount γ")
    p.add_argument("--lambda", dest="lam", type=float, help="trace decay λ")
    p.add_argument("--epsilon", type=float, help="ε-greedy exploration rate")
    p.add_argument("--tilings", type=int, help="number of tilings (default 8)")
    p.add_argument("--decision-interval", type=int, metavar="K",
                   help="simulation steps per decision (default 1)")
    p.add_argument("--episodes", type=int, help="episodes per run (default: the scenario's)")
    p.add_argument("--runs", type=int, default=1, help="independent runs (default 1)")
    add_seed(p, "seed of run 0; run r uses seed+r (default: the scenario's seed)")
    add_out(p, "DIR", "output directory")
    add_jobs(p, "parallel worker processes (default: all cores)")
    add_backend(p, "the runs")
    add_set(p, "any other controller or scenario option (repeatable)")
    p.add_argument("--checkpoint-every", type=int, default=500, metavar="N",
                   help="save each run's learner every N episodes, for resuming (default 500: "
                        "about half a second of learning; 0: at the end only)")
    p.add_argument("--overwrite", action="store_true",
                   help="discard results of a different configuration found in DIR")
    add_quiet(p)
    add_math(p)
    p.set_defaults(func=learn)


def _file_sha256(path: str) -> str:
    with open(path, "rb") as f:
        return hashlib.sha256(f.read()).hexdigest()


def build_options(args: argparse.Namespace) -> dict[str, str]:
    options = parse_sets(args.set)
    for attr, key in FLAG_OPTIONS:
        v = getattr(args, attr, None)
        if v is not None:
            options[key] = str(v)
    return options


def flag_spellings(args: argparse.Namespace) -> dict[str, str]:
    """Option key -> the flag that set it as the user wrote it (``--gamma 1.5``), for messages."""
    return {key: f"--{key.replace('_', '-')} {getattr(args, attr)}"
            for attr, key in FLAG_OPTIONS if getattr(args, attr, None) is not None}


def probe_scenario(path: str, options: dict[str, str], seed: int, math: str,
                   spelled: dict[str, str] | None = None) -> dict[str, Any]:
    """Build the scene once (options are checked here, before any worker starts) and return the
    resolved configuration: learner settings, scenario settings, default episode count."""
    from tbsim import dsc
    from tbsim.controllers.learning.base import LearningControlSystem
    from tbsim.kernel import Kernel
    from tbsim.kernel.loader import ControllerError
    from tbsim.scenarios import find_referee

    scene = dsc.load(path)
    kernel = Kernel(scene, seed=seed, timeout=0, trials=1, options={**options, "episodes": "1"},
                    math=math)
    check_scene_options(kernel.scene, kernel.registry, options, False, spelled)  # typos warn, as in run
    try:
        world = kernel.start_trial()
    except ControllerError as exc:  # a bad option is the user's error, not the controller's
        if isinstance(exc.__cause__, TbsimError):
            raise exc.__cause__ from None
        raise
    referee = find_referee(world)
    if referee is None:
        raise TbsimError(f"{path}: not a learning scenario (it has no episode referee object, "
                         "e.g. tbsim.scenarios.ShootingReferee)")
    learners = [c for c in world.controllers if isinstance(c, LearningControlSystem)]
    if len(learners) != 1:
        raise TbsimError(f"{path}: tbsim learn needs exactly one learning controller "
                         f"(found {len(learners)})")
    ctl = learners[0]
    dictionary = scene.settings.dictionary_map
    default_episodes = int(float(dictionary.get("episodes", "200") or 200))
    return {
        "learner": {"controller": type(ctl).__name__, **ctl.settings.signature(),
                    "actions_deg": list(ctl.adapter.actions_deg),
                    "state": list(ctl.adapter.space.names)},
        "scenario": referee.snapshot(),
        "default_episodes": default_episodes,
        "scene_seed": scene.settings.seed,
    }


def config_columns(learner: dict[str, Any], scenario: str) -> tuple[tuple[str, str], ...]:
    from tbsim.experiments.results import format_number

    alpha = learner["alpha_total"]
    per_weight = learner["alpha_per_weight"]
    if alpha is None:
        alpha = per_weight * learner["tilings"]
    if per_weight is None:
        per_weight = alpha / learner["tilings"]
    return (
        ("scenario", scenario),
        ("algorithm", learner["algorithm"]),
        ("traces", learner["traces"]),
        ("alpha", format_number(alpha)),
        ("alpha_per_weight", format_number(per_weight)),
        ("gamma", format_number(learner["gamma"])),
        ("lambda", format_number(learner["lam"])),
        ("epsilon", format_number(learner["epsilon"])),
    )


def learn(args: argparse.Namespace) -> int:
    from tbsim import __version__
    from tbsim.experiments.parallel import run_specs
    from tbsim.experiments.results import merge_runs, read_json_object, run_paths, write_json
    from tbsim.experiments.runner import LearningRunSpec

    check_backend_args(args)
    if not os.path.isfile(args.file):
        raise TbsimError(f"{args.file}: no such scenario file")
    if args.runs < 1:
        raise TbsimError(f"--runs must be at least 1 (got {args.runs})")
    if args.episodes is not None and args.episodes < 1:
        raise TbsimError(f"--episodes must be at least 1 (got {args.episodes})")
    check_jobs(args)
    if args.checkpoint_every < 0:
        raise TbsimError("--checkpoint-every must be 0 or more")
    math = math_of(args)
    options = build_options(args)
    probe_seed = args.seed if args.seed is not None else 0
    info = probe_scenario(args.file, options, probe_seed, math, flag_spellings(args))
    seed0 = args.seed if args.seed is not None else max(0, info["scene_seed"])
    episodes = args.episodes if args.episodes is not None else info["default_episodes"]
    if seed0 + args.runs - 1 > (1 << 63) - 1:
        raise TbsimError(f"--seed {seed0} with --runs {args.runs}: run r uses seed + r, and the last"
                         " one would be past a Java long's range")
    config = {
        "scenario_file": os.path.abspath(args.file),
        "scenario_sha256": _file_sha256(args.file),
        "options": options,
        "seed": seed0,
        "math": math,
        "learner": info["learner"],
        "scenario": info["scenario"],
    }
    out = args.out
    manifest_path = os.path.join(out, "manifest.json")
    if os.path.exists(manifest_path):
        old = {} if args.overwrite and not _is_json_object(manifest_path) else \
            read_json_object(manifest_path, "tbsim learn manifest")
        old_config = old.get("config")
        if not isinstance(old_config, dict):
            old_config = {}
        diff = sorted(k for k in config if old_config.get(k) != config[k])
        if diff and not args.overwrite:
            raise TbsimError(
                f"{out} holds results of a different configuration (differs in "
                f"{', '.join(diff)}); choose another --out or pass --overwrite")
        if diff:
            shutil.rmtree(os.path.join(out, "runs"), ignore_errors=True)
        elif isinstance(old.get("episodes"), int) and old["episodes"] > episodes and not args.overwrite:
            raise TbsimError(f"{out} has runs of {old['episodes']} episodes; --episodes "
                             f"{episodes} would drop some (pass --overwrite to start again)")
    os.makedirs(os.path.join(out, "runs"), exist_ok=True)
    for r in range(args.runs):  # a damaged run state is named here, before any run starts
        state_path = run_paths(out, r)["state"]
        if os.path.exists(state_path):
            read_json_object(state_path, "run state", "delete it to play that run again")
    write_json(manifest_path, {"config": config, "episodes": episodes, "runs": args.runs,
                               "tbsim_version": __version__,
                               "command": ["tbsim", "learn", *sys.argv[2:]]})
    columns = config_columns(info["learner"], info["scenario"]["scenario"])
    specs = [
        LearningRunSpec(args.file, r, seed0 + r, episodes, tuple(sorted(options.items())), math, out,
                args.checkpoint_every, True, columns)
        for r in range(args.runs)
    ]
    outcomes, failures = run_specs(specs, jobs=args.jobs, progress=None if not args.quiet else False,
                                    backend=args.backend, address=args.address)
    for f in failures:
        print(f"run {f.spec.run} (seed {f.spec.seed}) failed: {f.error}", file=sys.stderr)
    done = [s for s in specs if os.path.exists(run_paths(out, s.run)["state"])]
    merge_runs([run_paths(out, s.run)["csv"] for s in done], os.path.join(out, "episodes.csv"))
    summary = summarise(out, specs)
    write_json(os.path.join(out, "summary.json"), summary)
    if not args.quiet:
        print_summary(summary, outcomes, out)
    return 1 if failures else 0


def _is_json_object(path: str) -> bool:
    from tbsim.errors import TbsimError
    from tbsim.experiments.results import read_json_object

    try:
        read_json_object(path, "manifest")
    except TbsimError:
        return False
    return True


def summarise(out: str, specs: list[Any]) -> dict[str, Any]:
    from collections import Counter

    from tbsim.experiments.results import read_rows, run_paths

    runs = []
    for s in specs:
        rows = read_rows(run_paths(out, s.run)["csv"])
        rewards = [float(r["reward"]) for r in rows]
        tail = rewards[-max(1, len(rewards) // 10):] if rewards else []
        runs.append({
            "run": s.run, "seed": s.seed, "episodes": len(rows),
            "mean_return": sum(rewards) / len(rewards) if rewards else None,
            "mean_return_last_10pc": sum(tail) / len(tail) if tail else None,
            "mean_steps": (sum(int(r["steps"]) for r in rows) / len(rows)) if rows else None,
            "outcomes": dict(Counter(r["outcome"] for r in rows)),
        })
    return {"runs": runs}


def print_summary(summary: dict[str, Any], outcomes: list[Any], out: str) -> None:
    wall = {o.run: o for o in outcomes}
    print(f"{'run':>4} {'seed':>6} {'episodes':>8} {'mean return':>12} {'last 10%':>10} "
          f"{'steps/ep':>9}  outcomes")
    for r in summary["runs"]:
        mr = "-" if r["mean_return"] is None else f"{r['mean_return']:.3f}"
        lt = "-" if r["mean_return_last_10pc"] is None else f"{r['mean_return_last_10pc']:.3f}"
        ms = "-" if r["mean_steps"] is None else f"{r['mean_steps']:.1f}"
        oc = " ".join(f"{k}={v}" for k, v in sorted(r["outcomes"].items()))
        print(f"{r['run']:>4} {r['seed']:>6} {r['episodes']:>8} {mr:>12} {lt:>10} {ms:>9}  {oc}")
    new = sum(o.new_episodes for o in wall.values())
    steps = sum(o.steps for o in wall.values())
    secs = sum(o.wall_s for o in wall.values())
    if new and secs > 0:
        print(f"{new} new episodes, {steps} steps in {secs:.1f} s of run time "
              f"({new / secs:.1f} episodes/s, {steps / secs:.0f} steps/s per worker)")
    print(f"results: {os.path.join(out, 'episodes.csv')}")
