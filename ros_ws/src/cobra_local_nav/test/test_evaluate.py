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


def test_teacher_warmup_follows_the_scripted_gait_in_the_env_action_kind():
    """The rollout worker's scripted warm-up emits the teacher's wave parameters (+ noise)."""
    from cobra_local_nav.gaits import get_gait
    from cobra_local_nav.learning.rollout import RolloutWorker
    from cobra_local_nav.learning.sac import scale_action
    spec = {"id": "CobraCPG-v0", "kwargs": {"tactile": False, "action": "wave", "terrain": "T1", "episode_time": 2.0}}
    worker = RolloutWorker(spec, {"kind": "gaussian", "hidden": [8, 8]}, seed=0, warmup_noise=0.0)
    out = worker.collect(6, "scripted_sidewinding")
    acts = scale_action(out["batch"]["act"], worker.low, worker.high)
    g = get_gait("sidewinding")
    assert acts[:, [0, 1, 2, 3, 5]] == __import__("pytest").approx(
        np.tile([g.R_yaw, g.R_pitch, g.kappa, g.psi, g.delta], (6, 1)), abs=1e-5)
    assert set(np.round(np.abs(acts[:, 4]), 4)) == {5.0}
