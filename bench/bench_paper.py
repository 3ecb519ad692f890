"""Speed of the learning scenarios: episodes and steps per second, and where the time goes.

    python3 bench/bench_paper.py [--episodes N] [--fast] [--profile]

For each scenario (shooting, interception at the paper's α, interception with α per weight, which
learns and so has shorter episodes) it runs one learning run in this process and prints episodes/s
and simulation steps/s, then the same run with every part timed separately: the agent's calls
(features, action choice, TD update: the learning library), the rest of the learning controller
(adapter and behaviour), the scripted goalie, the physics of robots and ball, and the episode
referee. Times are CPU time of this process (time.process_time), so other load on a shared machine
counts little. Prints figures; asserts nothing.
"""

from __future__ import annotations

import argparse
import cProfile
import pstats
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from tbsim import dsc  # noqa: E402
from tbsim.controllers.learning.base import LearningControlSystem  # noqa: E402
from tbsim.kernel import Kernel  # noqa: E402
from tbsim.scenarios import find_referee  # noqa: E402

CASES = (
    ("shooting", "descriptions/shooting.dsc", {"alpha": "0.1"}),
    ("interception", "descriptions/interception.dsc", {"alpha": "0.007"}),
    ("interception, α per weight 0.007", "descriptions/interception.dsc",
     {"alpha_per_weight": "0.007"}),
)


def build(path: str, episodes: int, options: dict[str, str], math: str):  # type: ignore[no-untyped-def]
    k = Kernel(dsc.load(str(ROOT / path)), seed=1, timeout=0, trials=1, math=math,
               options={**options, "episodes": str(episodes)})
    world = k.start_trial()
    return k, world, find_referee(world)


def plain(path: str, episodes: int, options: dict[str, str], math: str) -> tuple[float, int]:
    k, world, ref = build(path, episodes, options, math)
    t0 = time.process_time()
    while not ref.finished:
        k.run_trial(max_steps=2000)
    return time.process_time() - t0, k.steps


def split(path: str, episodes: int, options: dict[str, str], math: str) -> dict[str, float]:
    """Seconds per part, by wrapping each part's entry point with a CPU-time accumulator."""
    k, world, ref = build(path, episodes, options, math)
    acc: dict[str, float] = {}
    clock = time.process_time

    def timed(name: str, fn):  # type: ignore[no-untyped-def]
        def wrapper(*a, **kw):  # type: ignore[no-untyped-def]
            t = clock()
            try:
                return fn(*a, **kw)
            finally:
                acc[name] = acc.get(name, 0.0) + clock() - t
        return wrapper

    for c in world.controllers:
        if isinstance(c, LearningControlSystem):
            for m in ("start", "step", "end"):
                setattr(c.agent, m, timed("agent (tbsim.learning)", getattr(c.agent, m)))
            c.step = timed("learning controller, total", c.step)
        else:
            c.step = timed("scripted goalie", c.step)
    for o in world.movers:
        name = "episode referee (incl. agent.end)" if o is ref else "physics (robots, ball)"
        o.step = timed(name, o.step)
    t0 = clock()
    while not ref.finished:
        k.run_trial(max_steps=2000)
    acc["total"] = clock() - t0
    acc["steps"] = k.steps
    return acc


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--episodes", type=int, default=300)
    ap.add_argument("--fast", action="store_true", help="platform math instead of fdlibm")
    ap.add_argument("--profile", action="store_true", help="cProfile the interception case")
    args = ap.parse_args()
    math = "fast" if args.fast else "exact"
    print(f"{args.episodes} episodes per case, {math} math, CPU time of this process\n")
    for name, path, opts in CASES:
        secs, steps = plain(path, args.episodes, opts, math)
        print(f"{name}: {args.episodes / secs:7.1f} episodes/s  {steps / secs:8.0f} steps/s  "
              f"({steps / args.episodes:.1f} steps/episode, {1e6 * secs / steps:.1f} µs/step)")
        parts = split(path, args.episodes, opts, math)
        total = parts.pop("total")
        n = parts.pop("steps")
        agent = parts.get("agent (tbsim.learning)", 0.0)
        ctl = parts.pop("learning controller, total", 0.0)
        parts["learning controller: adapter + behaviour"] = ctl - agent + 0.0
        parts["kernel loop and the rest"] = total - sum(parts.values())
        for part, s in sorted(parts.items(), key=lambda kv: -kv[1]):
            print(f"    {part:<44} {100 * s / total:5.1f}%  {1e6 * s / n:6.1f} µs/step")
        print()
    if args.profile:
        _, path, opts = CASES[2]
        k, world, ref = build(path, args.episodes, opts, math)
        prof = cProfile.Profile()
        prof.enable()
        while not ref.finished:
            k.run_trial(max_steps=2000)
        prof.disable()
        pstats.Stats(prof).sort_stats("tottime").print_stats(20)


if __name__ == "__main__":
    main()
