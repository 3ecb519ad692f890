"""Train the shooter with Stable-Baselines3's DQN on ``tbsim/Shooting-v0``.

The same environment as the Sarsa(λ) example: the paper's four state variables, 19 kick
directions carried out by the aim-and-kick behaviour, +100 for a goal, −1 per step, a 200-step
time limit. The script compares the greedy DQN policy with random kick directions on the same
evaluation episodes (mean return and goal rate).

    pip install 'tbsim[gym]' stable-baselines3     # CPU torch is enough
    python docs/examples/gym/train_shooter_dqn.py --timesteps 30000
"""

from __future__ import annotations

import argparse
import time

import gymnasium as gym

import tbsim.envs  # noqa: F401  (registers tbsim/Shooting-v0)


def evaluate(env: gym.Env, policy, episodes: int, seed: int) -> tuple[float, float]:
    """(mean return, goal rate) of ``policy`` over ``episodes`` episodes from ``seed`` on."""
    goals = 0
    total = 0.0
    for episode in range(episodes):
        obs, _ = env.reset(seed=seed if episode == 0 else None)
        while True:
            obs, reward, terminated, truncated, info = env.step(policy(obs))
            total += reward
            if terminated or truncated:
                goals += info["event"] == "goal"
                break
    return total / episodes, goals / episodes


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--timesteps", type=int, default=30000)
    parser.add_argument("--eval-episodes", type=int, default=200)
    parser.add_argument("--seed", type=int, default=1)
    args = parser.parse_args()
    try:
        from stable_baselines3 import DQN
    except ImportError:
        raise SystemExit("this example needs Stable-Baselines3: pip install stable-baselines3")

    env = gym.make("tbsim/Shooting-v0")
    model = DQN("MlpPolicy", env, learning_rate=1e-3, buffer_size=50_000, learning_starts=1000,
                batch_size=64, gamma=0.93, train_freq=4, target_update_interval=1000,
                exploration_fraction=0.3, exploration_final_eps=0.05, seed=args.seed, verbose=0)
    t0 = time.perf_counter()
    model.learn(total_timesteps=args.timesteps)
    print(f"trained {args.timesteps} steps in {time.perf_counter() - t0:.1f} s")

    eval_env = gym.make("tbsim/Shooting-v0")
    eval_env.action_space.seed(args.seed)
    seed = 10_000 + args.seed  # the same evaluation episodes for both policies
    dqn = evaluate(eval_env, lambda obs: int(model.predict(obs, deterministic=True)[0]),
                   args.eval_episodes, seed)
    rnd = evaluate(eval_env, lambda obs: eval_env.action_space.sample(), args.eval_episodes, seed)
    print(f"{args.eval_episodes} evaluation episodes: greedy DQN mean return {dqn[0]:.1f}, "
          f"goals {dqn[1]:.1%}; random kick directions mean return {rnd[0]:.1f}, "
          f"goals {rnd[1]:.1%}")
    print("(with the tracking goalie most of the gain is aiming and kicking sooner, not scoring)")


if __name__ == "__main__":
    main()
