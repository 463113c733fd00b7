import warnings

import gymnasium as gym
import numpy as np
from gymnasium.utils.env_checker import check_env

import cobra_local_nav.learning  # noqa: F401  (registers CobraCPG-v0, CobraAdaptive-v0)
from cobra_local_nav.gaits import get_gait


def test_registered_and_checked():
    env = gym.make("CobraCPG-v0", terrain="T1")
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        check_env(env.unwrapped, skip_render_check=True)
    assert env.action_space.shape == (43,)
    assert env.observation_space["tactile"].shape == (50, 207)   # 1 s at 50 Hz


def test_policy_step_and_reward():
    env = gym.make("CobraCPG-v0", terrain="T1")
    obs, info = env.reset(seed=1)
    t0 = info.get("time", 0.0)
    obs, reward, terminated, truncated, info = env.step(get_gait("sidewinding").action())
    assert t0 == 0.0 and abs(info["time"] - 0.5) < 1e-9             # one policy step: 0.5 s of sim time
    assert reward == info["r1"] + info["r2"]
    assert obs["tactile"].shape == (50, 207) and obs["tactile"][-25:].sum() > 0


def test_state_only_variant():
    env = gym.make("CobraCPG-v0", terrain="T2", tactile=False)
    obs, _ = env.reset(seed=0)
    assert obs.shape == (21,)


def test_wave_action_expands_to_the_scripted_gait_inputs():
    import gymnasium as gym
    from cobra_local_nav.gaits import FIELDS, get_gait
    env = gym.make("CobraCPG-v0", tactile=False, action="wave", episode_time=1.0)
    assert env.action_space.shape == (6,)
    g = get_gait("sidewinding")
    wave = np.array([getattr(g, k) for k in FIELDS])
    full = gym.make("CobraCPG-v0", tactile=False, episode_time=1.0)
    env.reset(seed=3)
    full.reset(seed=3)
    a = env.step(wave)[0]
    b = full.step(g.action())[0]
    assert np.array_equal(a, b)
