"""Train the shooter with tbsim's own Sarsa(λ) through the Gymnasium API.

The agent is the one ``tbsim learn descriptions/shooting.dsc`` would build for the same seed
(``env.unwrapped.make_agent(seed)``: the paper's 8×8×10×10 tile grid with 8 random-offset
tilings, α = 0.1, γ = 0.93, λ = 0.9, ε = 0.1, replacing traces), driven by the episode runner
of spec §6.2. With ``--check-native`` the script also runs the native learning run of that seed
and shows that both give the same returns, episode for episode.

    python docs/examples/gym/train_shooter_sarsa.py --episodes 500
    python docs/examples/gym/train_shooter_sarsa.py --episodes 100 --check-native

Needs the ``gym`` extra (``pip install 'tbsim[gym]'``).
"""

from __future__ import annotations

import argparse
import time

import gymnasium as gym

import tbsim.envs  # noqa: F401  (registers tbsim/Shooting-v0)


def train(episodes: int, seed: int, report_every: int) -> list[float]:
    env = gym.make("tbsim/Shooting-v0")
    agent = env.unwrapped.make_agent(seed)
    returns: list[float] = []
    goals = 0
    t0 = time.perf_counter()
    steps = 0
    for episode in range(episodes):
        obs, info = env.reset(seed=seed if episode == 0 else None)
        action = agent.start(obs)
        total = 0.0
        while True:
            obs, reward, terminated, truncated, info = env.step(action)
            steps += 1
            total += reward
            if terminated:  # goal or miss: no bootstrap
                agent.end(reward)
                break
            if truncated:  # the 200-step time limit: bootstrap from the last state
                agent.end(reward, observation=obs)
                break
            action = agent.step(reward, obs)
        returns.append(total)
        goals += info["event"] == "goal"
        if (episode + 1) % report_every == 0:
            recent = returns[-report_every:]
            print(f"episodes {episode + 1 - report_every:5d}-{episode:5d}: mean return "
                  f"{sum(recent) / len(recent):8.2f}, goals so far {goals}")
    wall = time.perf_counter() - t0
    print(f"{episodes} episodes, {steps} steps in {wall:.1f} s ({steps / wall:,.0f} steps/s)")
    env.close()
    return returns


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--episodes", type=int, default=500)
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--report-every", type=int, default=50)
    parser.add_argument("--check-native", action="store_true",
                        help="also run the native learning run of this seed and compare")
    args = parser.parse_args()
    returns = train(args.episodes, args.seed, max(1, args.report_every))
    if args.check_native:
        from tbsim.envs.session import scene_path
        from tbsim.experiments.runner import LearningRunSpec, execute_run

        native = execute_run(LearningRunSpec(scenario=scene_path("shooting"), run=0,
                                             seed=args.seed, episodes=args.episodes,
                                             save_weights=False))
        same = list(native.returns) == returns
        print("native tbsim learn run of the same seed:",
              "identical returns" if same else "DIFFERENT returns")
        if not same:
            raise SystemExit(1)


if __name__ == "__main__":
    main()
