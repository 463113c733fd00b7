import gymnasium as gym
import numpy as np

import cobra_local_nav.learning  # noqa: F401  (registers CobraCPG-v0, CobraAdaptive-v0)
from cobra_local_nav.learning.episodes import run_episodes, SteeredGait


def test_scripted_steering_runs_as_an_env_policy_and_beats_standing_still():
    env = gym.make("CobraCPG-v0", tactile=False, terrain="T1", episode_time=8.0)
    seeds = [10_000, 10_001]
    moving = run_episodes(env, SteeredGait("sidewinding"), seeds)
    still = run_episodes(env, lambda e, o: np.zeros(43, np.float32), seeds)   # R = 0: no motion
    assert [r["length"] for r in still] == [16, 16]
    assert np.mean([r["return"] for r in moving]) > np.mean([r["return"] for r in still])


def test_teacher_warmup_follows_the_scripted_gait_in_the_env_action_kind():
    """The rollout worker's scripted warm-up emits the teacher's wave parameters (+ noise)."""
    from cobra_local_nav.gaits import get_gait
    from cobra_local_nav.learning.rollout import RolloutWorker
    from cobra_local_nav.networks import scale_action
    spec = {"id": "CobraCPG-v0", "kwargs": {"tactile": False, "action": "wave", "terrain": "T1", "episode_time": 2.0}}
    worker = RolloutWorker(spec, {"kind": "gaussian", "hidden": [8, 8]}, seed=0, warmup_noise=0.0)
    out = worker.collect(6, "scripted_sidewinding")
    acts = scale_action(out["batch"]["act"], worker.low, worker.high)
    g = get_gait("sidewinding")
    assert acts[:, [0, 1, 2, 3, 5]] == __import__("pytest").approx(
        np.tile([g.R_yaw, g.R_pitch, g.kappa, g.psi, g.delta], (6, 1)), abs=1e-5)
    assert set(np.round(np.abs(acts[:, 4]), 4)) == {5.0}


def test_paired_episodes_and_their_statistics():
    """episode_pairs cycles the held-out fields; paired() is the mean difference on the same
    episodes with its standard error (std ddof 1 / sqrt n); summary() keeps the returns."""
    import pytest
    from cobra_local_nav.learning.episodes import episode_pairs, paired, summary
    assert episode_pairs(30_000, 5, (100, 102)) == [(100, 30_000), (101, 30_001), (102, 30_002), (100, 30_003),
                                                   (101, 30_004)]
    a, b = [10.0, 12.0, 14.0, 16.0], [9.0, 10.0, 11.0, 12.0]
    d = paired(a, b)
    assert d["diff"] == pytest.approx(2.5) and d["sem"] == pytest.approx(np.std([1, 2, 3, 4], ddof=1) / 2)
    assert d["z"] == pytest.approx(2.5 / d["sem"]) and d["n"] == 4
    s = summary(a)
    assert s["mean"] == 13.0 and s["returns"] == a and s["sem"] == pytest.approx(np.std(a, ddof=1) / 2)
    with pytest.raises(ValueError, match="equal"):
        paired(a, b[:3])


def test_run_episodes_runs_each_pair_on_its_heightfield():
    env = gym.make("CobraCPG-v0", tactile=False, terrain="T2", episode_time=1.0)
    eps = run_episodes(env, SteeredGait("sidewinding"), [(100_000, 5), (100_001, 5), 7])
    assert [(e["terrain_seed"], e["seed"]) for e in eps] == [(100_000, 5), (100_001, 5), (0, 7)]
    assert eps[0]["return"] != eps[1]["return"]              # same reset seed, another field
