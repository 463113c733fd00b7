import numpy as np
import pytest

from cobra_local_nav.gaits import get_gait
from cobra_local_nav.learning.policy_io import PolicyFileError, save_policy
from cobra_local_nav.learning.sac import SquashedGaussianActor
from cobra_local_nav.library import GaitActor, load_library

BASE = {"kind": "gait", "terrains": ["T1"], "steps": 10, "seed": 0, "final_eval_return": 1.0,
        "obs_dim": 21, "hidden": [8, 8]}


def ship(folder, name, act_dim, action):
    actor = SquashedGaussianActor(21, act_dim, (8, 8))
    save_policy(folder / name, actor.state_dict(),
                {**BASE, "name": name, "act_dim": act_dim, "env": {"kwargs": {"action": action}}})
    return actor


@pytest.mark.parametrize("action,act_dim", [("full", 43), ("wave", 6)])
def test_gait_actor_gives_cpg_inputs_inside_their_ranges(tmp_path, action, act_dim):
    ship(tmp_path, "M1", act_dim, action)
    R, omega, theta, delta = GaitActor(tmp_path / "M1").inputs(np.random.default_rng(0).normal(size=21))
    assert R.shape == omega.shape == delta.shape == (11,) and theta.shape == (10,)
    assert (0 <= R).all() and (R <= 1.5).all() and (np.abs(omega) <= 5).all() and (np.abs(theta) <= np.pi).all()
    if action == "wave":                    # one frequency for the whole body
        assert np.ptp(omega) == 0.0


def test_library_refuses_a_missing_or_mismatched_gait(tmp_path):
    ship(tmp_path, "M1", 6, "full")         # 6 outputs but a 43-input action
    with pytest.raises(PolicyFileError, match="act_dim 6"):
        load_library(["M1"], tmp_path)
    with pytest.raises(PolicyFileError, match="M2"):
        load_library(["M2"], tmp_path)


def test_scripted_wave_action_is_the_preset():
    g = get_gait("sidewinding")
    from cobra_local_nav.gaits import wave_inputs
    full = np.concatenate(wave_inputs(g.R_yaw, g.R_pitch, g.kappa, g.psi, g.omega, g.delta))
    assert full == pytest.approx(g.action())
