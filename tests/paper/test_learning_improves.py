"""Short seeded runs learn: by a margin that the same agent without learning cannot reach."""

from __future__ import annotations

import numpy as np

from paperkit import INTERCEPTION, SHOOTING, run_episodes


def test_interceptor_learns_to_intercept_sooner() -> None:
    learned = run_episodes(INTERCEPTION, 300, seed=2, alpha_per_weight=0.007)
    fixed = run_episodes(INTERCEPTION, 60, seed=2, learning="false")
    late = np.mean([r.steps for r in learned[-50:]])
    random_policy = np.mean([r.steps for r in fixed])
    first = np.mean([r.steps for r in learned[:50]])
    # without learning the heading is drawn at random every step (about 78 steps per episode, and
    # no such agent gets below ~70); the learner ends near the best fixed heading's ~34 steps
    assert random_policy > 70 and first > 70
    assert late < 0.7 * random_policy
    assert np.mean([r.reward for r in learned[-50:]]) > np.mean([r.reward for r in fixed]) + 2.5


def test_shooter_learns() -> None:
    """Against the same agent with learning off (its kick direction changes every step). With the
    default tracking goalie most gain comes from aiming and kicking sooner, not from scoring."""
    learned = run_episodes(SHOOTING, 240, seed=4, alpha=0.15)
    fixed = run_episodes(SHOOTING, 60, seed=4, learning="false")
    late = np.mean([r.reward for r in learned[-60:]])
    random_policy = np.mean([r.reward for r in fixed])
    # no learning: the kick direction changes every step, so aiming takes long (mean ~ -100)
    assert late > random_policy + 25.0
