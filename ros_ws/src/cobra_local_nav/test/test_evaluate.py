import gymnasium as gym
import numpy as np

import cobra_local_nav  # noqa: F401
from cobra_local_nav.learning.evaluate import run_episodes, scripted


def test_scripted_steering_runs_as_an_env_policy_and_beats_standing_still():
    env = gym.make("CobraCPG-v0", tactile=False, terrain="T1", episode_time=8.0)
    seeds = [10_000, 10_001]
    moving = run_episodes(env, scripted("sidewinding"), seeds)
    still = run_episodes(env, lambda e, o: np.zeros(43, np.float32), seeds)   # R = 0: no motion
    assert [r["length"] for r in still] == [16, 16]
    assert np.mean([r["return"] for r in moving]) > np.mean([r["return"] for r in still])
