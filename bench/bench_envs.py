"""Speed of the Gymnasium / PettingZoo environments against the native controller path.

Scenario rows: the same learning run both ways — ``tbsim learn``'s path (a kernel trial of the
scenario .dsc whose LearningShooter / LearningInterceptor owns a Sarsa(λ) agent) against the same
agent (``env.unwrapped.make_agent(seed)``) driven through ``reset``/``step`` of the environment.
Both play the identical episodes (the script checks the returns), so the figures compare the
cost of the API only. Figures are agent decisions (= 50 ms simulation steps) per second of CPU
time (time.process_time, best of ``--repeats``), so other load on a shared machine does not count.

* ``native``          Kernel + the scenario's learning controller (what ``tbsim learn`` runs);
* ``env``             ShootingEnv() / InterceptionEnv() built directly (the referee's time cap);
* ``gym.make``        the registered id: TimeLimit + OrderEnforcing + PassiveEnvChecker;
* ``env, random``     the environment with random actions and no learner (its own cost).

Game rows (``robocup.dsc``, AIKHomoG v SchemaDemo): simulation steps per second of the native game
(``tbsim run``'s loop) and of the environments with some robots driven from outside (random
actions, sampled beforehand), the rest by their own teams. The scene is loaded outside the timing
in every row; environment construction (scene loading, a probe world) is outside it too.

    python3 bench/bench_envs.py            # all rows
    python3 bench/bench_envs.py --quick    # fewer episodes and repeats
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

import gymnasium as gym

import tbsim.envs
from tbsim.envs.session import scene_path


def cpu(fn, repeats: int) -> tuple[float, object]:
    best = float("inf")
    result = None
    for _ in range(repeats):
        t0 = time.process_time()
        result = fn()
        best = min(best, time.process_time() - t0)
    return best, result


# -- scenarios -----------------------------------------------------------------------------------

def native_run(scene, registry, seed: int, episodes: int) -> tuple[int, list[float]]:
    """(decisions, returns) of the native learning run (scene and registry loaded beforehand,
    as the environments have them)."""
    from tbsim.kernel import Kernel
    from tbsim.scenarios import find_referee

    kernel = Kernel(scene, registry=registry, seed=seed, timeout=0, trials=1,
                    options={"episodes": str(episodes), "first_episode": "0"})
    world = kernel.start_trial()
    referee = find_referee(world)
    while not referee.finished:
        kernel.run_trial(max_steps=2000)
    kernel.end_trial()
    return sum(r.steps for r in referee.records), [r.reward for r in referee.records]


def env_run(env, seed: int, episodes: int, agent=None, actions=None) -> tuple[int, list[float]]:
    """(decisions, returns) of the runner of spec §6.2; without an agent the actions come from
    ``actions`` (sampled beforehand: Box.sample alone costs more than a simulation step)."""
    decisions = 0
    returns = []
    sample = iter(actions).__next__ if actions is not None else None
    for e in range(episodes):
        obs, _ = env.reset(seed=seed if e == 0 else None)
        a = agent.start(obs) if agent is not None else sample()
        total = 0.0
        while True:
            obs, r, te, tr, _ = env.step(a)
            decisions += 1
            total += r
            if te or tr:
                if agent is not None:
                    agent.end(r) if te else agent.end(r, observation=obs)
                break
            a = agent.step(r, obs) if agent is not None else sample()
        returns.append(total)
    return decisions, returns


def sampled(space, n: int, seed: int) -> list:
    space.seed(seed)
    return [space.sample() for _ in range(n)]


def scenario_rows(name: str, env_id: str, cls, episodes: int, repeats: int, seed: int) -> None:
    from tbsim import dsc
    from tbsim.envs.session import env_registry

    scene = dsc.load(scene_path(name))
    registry = env_registry()
    t, (n, native_returns) = cpu(lambda: native_run(scene, registry, seed, episodes), repeats)
    print(f"  {name:12s} native            {n / t:10,.0f} decisions/s   ({n} decisions, "
          f"{episodes} episodes)")
    direct = cls()
    t, (n2, returns) = cpu(lambda: env_run(direct, seed, episodes, direct.make_agent(seed)),
                           repeats)
    same = "same episodes" if returns == native_returns else "DIFFERENT EPISODES"
    print(f"  {name:12s} env               {n2 / t:10,.0f} decisions/s   ({same})")
    made = gym.make(env_id)
    t, (n3, returns) = cpu(lambda: env_run(made, seed, episodes, made.unwrapped.make_agent(seed)),
                           repeats)
    same = "same episodes" if returns == native_returns else "DIFFERENT EPISODES"
    print(f"  {name:12s} gym.make          {n3 / t:10,.0f} decisions/s   ({same})")
    rnd = cls()
    acts = sampled(rnd.action_space, 800 * episodes, seed)
    t, (n4, _) = cpu(lambda: env_run(rnd, seed, episodes, actions=acts), repeats)
    print(f"  {name:12s} env, random       {n4 / t:10,.0f} decisions/s")
    cont = cls(continuous=True)
    acts = sampled(cont.action_space, 800 * episodes, seed)
    t, (n5, _) = cpu(lambda: env_run(cont, seed, max(1, episodes // 4), actions=acts), repeats)
    print(f"  {name:12s} continuous, rand  {n5 / t:10,.0f} decisions/s")


# -- games ---------------------------------------------------------------------------------------

def native_game(steps: int, seed: int):
    """A function that plays ``steps`` steps of the stock game (scene loaded beforehand)."""
    from tbsim import dsc
    from tbsim.envs.session import env_registry
    from tbsim.kernel import Kernel

    scene = dsc.load(scene_path("robocup"))
    registry = env_registry()

    def play() -> int:
        kernel = Kernel(scene, registry=registry, seed=seed)
        kernel.start_trial()
        kernel.run_trial(max_steps=steps)
        return steps

    return play


def robot_env_game(steps: int, seed: int):
    from tbsim.envs import SoccerRobotEnv

    env = SoccerRobotEnv("robocup", "west_1", max_steps=steps)
    acts = sampled(env.action_space, steps, seed)

    def play() -> int:
        env.reset(seed=seed)
        for a in acts:
            env.step(a)
        return steps

    return play


def team_env_game(steps: int, seed: int, west: int | None, east: int | None):
    from tbsim.envs.team import SoccerParallelEnv

    env = SoccerParallelEnv("robocup", west=west, east=east, max_steps=steps)
    acts = {a: sampled(env.action_space(a), steps, seed) for a in env.possible_agents}

    def play() -> int:
        env.reset(seed=seed)
        k = 0
        while env.agents:
            env.step({a: acts[a][k] for a in env.agents})
            k += 1
        return steps

    return play


def game_rows(steps: int, repeats: int, seed: int, teams: bool) -> None:
    rows = [
        ("native game (10 stock robots)", native_game(steps, seed)),
        ("SoccerRobotEnv, 1 learner + 9 stock", robot_env_game(steps, seed)),
    ]
    if teams:
        rows += [
            ("SoccerParallelEnv, 2 learners + 8 stock", team_env_game(steps, seed, 2, 0)),
            ("SoccerParallelEnv, 10 learners", team_env_game(steps, seed, None, None)),
        ]
    for label, fn in rows:
        t, n = cpu(fn, repeats)
        print(f"  {label:40s} {n / t:10,.0f} steps/s")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--quick", action="store_true")
    parser.add_argument("--repeats", type=int, default=None)
    parser.add_argument("--seed", type=int, default=1)
    args = parser.parse_args()
    repeats = args.repeats or (1 if args.quick else 3)
    shoot_eps, inter_eps, game_steps = (60, 20, 600) if args.quick else (300, 100, 3000)
    np.random.seed(args.seed)
    print(f"tbsim environments vs native, CPU time, best of {repeats} (math exact)")
    print("scenarios (Sarsa(λ) learner unless 'random'):")
    scenario_rows("shooting", "tbsim/Shooting-v0", tbsim.envs.ShootingEnv, shoot_eps, repeats,
                  args.seed)
    scenario_rows("interception", "tbsim/Interception-v0", tbsim.envs.InterceptionEnv, inter_eps,
                  repeats, args.seed)
    print(f"games, robocup.dsc, {game_steps} steps (learners act at random):")
    try:
        import pettingzoo  # noqa: F401
        teams = True
    except ImportError:
        print("  (PettingZoo not installed: team rows skipped)")
        teams = False
    game_rows(game_steps, repeats, args.seed, teams)


if __name__ == "__main__":
    main()
