"""Speed of tbsim.learning: agent steps per second and Mountain Car episodes per second.

Main figure (issue 5): Sarsa(λ) with replacing traces on a 4-variable state coded by the paper's
grid (8×8×10×10, 8 tilings, seeded random offsets), 19 actions, γ = 0.93, λ = 0.9, ε = 0.1,
alpha_total = 0.1, default cut-off zmin = 0.01. Goal: >= 20,000 steps/s (issue 5); compiled build,
>= 250,000 steps/s (issue 14: the Sarsa/Q(lambda) rows take the fused compiled step, see
docs/architecture.md). A "step" is one agent call (start, step or end), features included; the
observation stream is generated beforehand so only the learner is timed. Times are CPU time of this
process (time.process_time), best of several repeats, so that other load on a shared machine does
not count.

Streams: "walk" is a smooth random walk (about 0.08 tile widths per step and dimension, the size
of one 50 ms SoccerBots step), in 200-step episodes; "iid" draws every state uniformly (new tiles
every step: the most live traces). The n_weights table repeats the walk with the grid's indices
folded into 4,096 or 1,048,576 weights, to show that a step's cost does not grow with the weight
array.

    python3 bench/bench_learning.py              # all figures
    python3 bench/bench_learning.py --quick      # fewer steps
    python3 bench/bench_learning.py --profile    # cProfile of the main configuration
"""

from __future__ import annotations

import argparse
import cProfile
import pstats
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from tbsim.learning import (  # noqa: E402
    GridTileCoder,
    MountainCar,
    make_agent,
    mountain_car_coder,
    run_episode,
)

LOW = np.array([0.0, 0.0, -np.pi / 2, -np.pi / 2])
HIGH = np.array([1.5, 1.5, np.pi / 2, np.pi / 2])
TILES = [8, 8, 10, 10]
EPISODE = 200


def make_coder() -> GridTileCoder:
    return GridTileCoder(LOW, HIGH, TILES, 8, seed=1)


def make_stream(kind: str, n_steps: int, seed: int = 0) -> list[np.ndarray]:
    rng = np.random.default_rng(seed)
    if kind == "iid":
        return list(rng.uniform(LOW, HIGH, (n_steps, 4)))
    width = (HIGH - LOW) / np.array(TILES)
    s = rng.uniform(LOW, HIGH)
    out = []
    for _ in range(n_steps):
        s = s + rng.normal(0.0, 0.08, 4) * width
        s = np.where(s < LOW, 2 * LOW - s, s)
        s = np.where(s > HIGH, 2 * HIGH - s, s)
        out.append(s.copy())
    return out


class FoldedFeatures:
    """The grid's indices scattered over ``n_weights`` weights (same work per call)."""

    def __init__(self, coder: GridTileCoder, n_weights: int) -> None:
        self.coder = coder
        self.n_features = n_weights
        self.num_tilings = coder.num_tilings

    def __call__(self, obs: np.ndarray) -> np.ndarray:
        return (self.coder(obs) * 2654435761) % self.n_features


def drive(agent, stream: list[np.ndarray], episode: int = EPISODE) -> tuple[float, int, float]:
    """Run the stream through the agent; returns (seconds, agent calls, mean live traces)."""
    calls = 0
    live = 0
    t0 = time.process_time()
    for start in range(0, len(stream) - episode + 1, episode):
        agent.start(stream[start])
        for obs in stream[start + 1: start + episode]:
            agent.step(-1.0, obs)
        live += agent.n_traces
        agent.end(100.0 if (start // episode) % 3 == 0 else 0.0)
        calls += episode + 1
    return time.process_time() - t0, calls, live / max(1, len(stream) // episode)


def steps_per_second(name: str, stream, repeats: int, features=None, **kw) -> tuple[float, float]:
    best = float("inf")
    live = 0.0
    calls = 0
    for _ in range(repeats):
        coder = features if features is not None else make_coder()
        agent = make_agent(name, 19, None, coder, alpha_total=0.1, gamma=0.93, lam=0.9,
                           epsilon=0.1, seed=7, **kw)
        drive(agent, stream[: 4 * EPISODE])  # warm-up: allocations, caches
        agent = make_agent(name, 19, None, coder, alpha_total=0.1, gamma=0.93, lam=0.9,
                           epsilon=0.1, seed=7, **kw)
        seconds, calls, live = drive(agent, stream)
        best = min(best, seconds)
    return calls / best, live


def bench_agents(n_steps: int, repeats: int) -> None:
    walk = make_stream("walk", n_steps)
    iid = make_stream("iid", n_steps)
    print(f"agent steps/s: 4 variables, grid 8x8x10x10, 8 tilings, 19 actions, gamma 0.93, "
          f"lambda 0.9, eps 0.1, zmin 0.01; {n_steps} steps, best of {repeats}")
    print(f"  {'algorithm':<28}{'traces':<18}{'stream':<8}{'steps/s':>10}{'live traces':>13}")
    rows = [
        ("sarsa_lambda", "replacing", walk, "walk"),
        ("sarsa_lambda", "replacing", iid, "iid"),
        ("sarsa_lambda", "accumulating", walk, "walk"),
        ("sarsa_lambda", "replacing-clear", walk, "walk"),
        ("sarsa_lambda", "none", walk, "walk"),
        ("watkins_q_lambda", "replacing", walk, "walk"),
        ("naive_q_lambda", "replacing", walk, "walk"),
        ("peng_q_lambda", "replacing", walk, "walk"),
        ("true_online_sarsa_lambda", "dutch", walk, "walk"),
    ]
    for name, traces, stream, label in rows:
        rate, live = steps_per_second(name, stream, repeats, traces=traces)
        print(f"  {name:<28}{traces:<18}{label:<8}{rate:>10,.0f}{live:>13.0f}")
    print("weight-array size (sarsa_lambda, replacing, walk, grid indices folded; the two sizes "
          "alternate over the repeats):")
    sizes = (4096, 1_048_576)
    best = {n: 0.0 for n in sizes}
    live = {n: 0.0 for n in sizes}
    for _ in range(repeats):
        for n_weights in sizes:
            rate, live[n_weights] = steps_per_second(
                "sarsa_lambda", walk, 1, features=FoldedFeatures(make_coder(), n_weights),
                traces="replacing")
            best[n_weights] = max(best[n_weights], rate)
    for n_weights in sizes:
        mb = n_weights * 19 * 8 / 1e6
        print(f"  n_weights {n_weights:>9,} ({mb:>6.1f} MB of weights): {best[n_weights]:>8,.0f} "
              f"steps/s, {live[n_weights]:.0f} live traces")


def bench_mountain_car(runs: int) -> None:
    for lam, traces in ((0.0, "replacing"), (0.9, "replacing")):
        episodes = steps = 0
        t0 = time.process_time()
        for r in range(runs):
            coder = mountain_car_coder()
            agent = make_agent("sarsa", 3, None, coder, alpha_total=0.5, gamma=1.0, lam=lam,
                               epsilon=0.0, seed=r, traces=traces)
            env = MountainCar(seed=1000 + r)
            for _ in range(50):
                steps += run_episode(env, agent, max_steps=10_000).steps
                episodes += 1
        seconds = time.process_time() - t0
        print(f"Mountain Car, Sarsa(lambda={lam}) {traces}, tiles3 IHT(4096) 8 tilings, "
              f"alpha_total 0.5, episodes 1-50 x {runs} runs: {episodes / seconds:,.1f} "
              f"episodes/s, {steps / seconds:,.0f} steps/s (mean {steps / episodes:.0f} "
              f"steps/episode)")


def profile(n_steps: int) -> None:
    stream = make_stream("walk", n_steps)
    agent = make_agent("sarsa", 19, None, make_coder(), alpha_total=0.1, gamma=0.93, lam=0.9,
                       epsilon=0.1, seed=7, traces="replacing")
    prof = cProfile.Profile()
    prof.enable()
    drive(agent, stream)
    prof.disable()
    pstats.Stats(prof).sort_stats("tottime").print_stats(15)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="fewer steps and runs")
    parser.add_argument("--profile", action="store_true", help="cProfile the main configuration")
    args = parser.parse_args()
    if args.profile:
        profile(20_000)
        return
    n_steps, repeats, runs = (10_000, 3, 3) if args.quick else (40_000, 5, 10)
    bench_agents(n_steps, repeats)
    bench_mountain_car(runs)


if __name__ == "__main__":
    main()
