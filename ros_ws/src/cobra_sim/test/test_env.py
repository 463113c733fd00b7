import warnings

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

import cobra_sim.env  # noqa: F401  (registers CobraTerrain-v0)
from cobra_sim.params import ParamError


def test_registered_and_checked():
    env = gym.make("CobraTerrain-v0", terrain="T3", terrain_seed=2)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        # Rendering needs an OpenGL context, which a headless CI machine lacks.
        check_env(env.unwrapped, skip_render_check=True)
    assert env.observation_space["state"].shape == (21,)
    assert env.observation_space["tactile"].shape == (207,)
    assert env.action_space.shape == (11,)


def test_reset_is_deterministic():
    env = gym.make("CobraTerrain-v0", terrain="T2")
    runs = []
    for _ in range(2):
        obs, info = env.reset(seed=11)
        traj = [obs["state"]]
        for k in range(30):
            obs, *_ = env.step(np.full(11, 0.3 * np.sin(k / 5)))
            traj.append(obs["state"])
        runs.append(np.array(traj))
    assert np.array_equal(runs[0], runs[1])
    other, _ = env.reset(seed=12)
    assert not np.allclose(other["state"][14:17], runs[0][0][14:17])


def test_reward_is_r1_plus_r2_and_goal_in_range():
    env = gym.make("CobraTerrain-v0", terrain="T1", goal_distance=(2.0, 3.0))
    obs, info = env.reset(seed=0)
    assert 1.8 < info["distance"] < 3.2
    _, reward, terminated, truncated, info = env.step(np.zeros(11))
    assert reward == pytest.approx(info["r1"] + info["r2"])
    assert info["r1"] == pytest.approx(1 / (0.1 + info["distance"]))
    assert not terminated and not truncated


def test_reaching_the_goal_is_a_success_that_does_not_end_the_episode():
    env = gym.make("CobraTerrain-v0", terrain="T1", goal_distance=(2.0, 3.0), goal_tolerance=5.0)
    env.reset(seed=0)
    for _ in range(3):
        _, _, terminated, truncated, info = env.step(np.zeros(11))
        assert info["success"] and not terminated and not truncated
    env.reset(seed=1)
    env.unwrapped.goal_tolerance = 0.01                 # a new episode starts unsuccessful
    assert not env.step(np.zeros(11))[4]["success"]


def test_truncation_after_episode_time():
    env = gym.make("CobraTerrain-v0", terrain="T1", episode_time=0.05)
    env.reset(seed=0)
    flags = [env.step(np.zeros(11))[3] for _ in range(5)]
    assert flags == [False] * 4 + [True]


def test_bad_kwargs():
    with pytest.raises(ParamError, match="unknown preset"):
        gym.make("CobraTerrain-v0", terrain="moon")
    with pytest.raises(ParamError, match="terrain_seed"):
        gym.make("CobraTerrain-v0", terrain_seed=1.5)
    with pytest.raises(ParamError, match="goal_distance"):
        gym.make("CobraTerrain-v0", goal_distance=(3.0, 1.0))


def test_terrain_seeds_draw_a_field_per_episode_and_the_reset_option_picks_one():
    """terrain_seeds: a fresh heightfield from the range at each reset, deterministic per reset
    seed; options={"terrain_seed": s} runs field s (the evaluation's pairing); a fixed
    terrain_seed keeps the one field."""
    env = gym.make("CobraTerrain-v0", terrain="T2", terrain_seeds=(10, 20), episode_time=0.1)
    drawn = [env.reset(seed=s)[1]["terrain_seed"] for s in range(8)]
    assert all(10 <= d <= 20 for d in drawn) and len(set(drawn)) > 2
    assert env.reset(seed=3)[1]["terrain_seed"] == drawn[3]
    first = env.unwrapped.world.heights.copy()
    _, info = env.reset(seed=3, options={"terrain_seed": 12345})
    assert info["terrain_seed"] == 12345 and env.unwrapped.world.seed == 12345
    assert not np.array_equal(env.unwrapped.world.heights, first)
    fixed = gym.make("CobraTerrain-v0", terrain="T2", terrain_seed=7, episode_time=0.1)
    assert {fixed.reset(seed=s)[1]["terrain_seed"] for s in range(4)} == {7}


@pytest.mark.parametrize("seeds", [(5, 1), (-1, 3), (1.5, 2), (1, 2, 3), "0-9"])
def test_a_bad_terrain_seed_range_is_refused(seeds):
    with pytest.raises(ParamError, match="terrain_seeds"):
        gym.make("CobraTerrain-v0", terrain="T1", terrain_seeds=seeds)


def test_a_descent_puts_the_goal_down_the_slope(draft_worlds):
    draft_worlds({"X1": {"description": "a descent", "friction": 0.9, "tilt_deg": 15.0, "goal": "downhill",
                         "layers": []}})
    env = gym.make("CobraTerrain-v0", terrain="X1", terrain_seeds=(0, 99))
    for s in range(6):
        env.reset(seed=s)
        e = env.unwrapped
        start, goal = e.sim.com()[:2], e.goal_pos[:2]
        drop = e.world.height_at(*start) - e.world.height_at(*goal)
        # within 45 degrees of straight down: at least cos(45) of the path's run is descent
        assert drop >= np.tan(np.radians(15.0)) * np.cos(np.radians(45.0)) * np.hypot(*(goal - start)) - 0.05


def test_a_missing_draft_worlds_file_is_named(monkeypatch):
    from cobra_sim import worlds
    monkeypatch.setenv(worlds.WORLDS_ENV, "/nonexistent/worlds.yaml")
    worlds._config_text.cache_clear()
    worlds._checked_config.cache_clear()
    try:
        with pytest.raises(ParamError, match="COBRA_WORLDS"):
            worlds.world_config()
    finally:
        monkeypatch.delenv(worlds.WORLDS_ENV)
        worlds._config_text.cache_clear()
        worlds._checked_config.cache_clear()
