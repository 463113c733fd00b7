"""The residual gait (cobra_local_nav.residual): base(s) + lambda * a and a yaw-only offset,
in CobraCPG-v0 (action: residual) and in /local_nav's GaitActor alike."""

import numpy as np
import pytest

from cobra_local_nav.learning.episodes import run_episodes, SteeredGait
from cobra_local_nav.learning.rollout import make_env
from cobra_local_nav.residual import FEATURES, RESIDUAL_DIM, ResidualWave

KW = {"tactile": False, "terrain": "T1", "episode_time": 3.0}


def test_a_zero_residual_is_the_steered_scripted_gait_exactly():
    """At a = 0 the residual env gives the same episodes, to the bit, as the steered preset."""
    res = make_env({"id": "CobraCPG-v0", "kwargs": {**KW, "action": "residual", "base_gait": "sidewinding"}})
    full = make_env({"id": "CobraCPG-v0", "kwargs": {**KW, "action": "full"}})
    assert res.observation_space.shape == (21 + FEATURES,) and res.action_space.shape == (RESIDUAL_DIM,)
    episodes = [(5, 1), (6, 2)]
    a = run_episodes(res, lambda env, obs: np.zeros(RESIDUAL_DIM), episodes)
    b = run_episodes(full, SteeredGait("sidewinding"), episodes)
    assert [e["return"] for e in a] == [e["return"] for e in b]
    c = run_episodes(res, lambda env, obs: np.r_[np.zeros(RESIDUAL_DIM - 1), 1.0], episodes)
    assert [e["return"] for e in c] != [e["return"] for e in a]          # the offset acts


def test_corrections_act_in_the_direction_of_travel_and_stay_in_range():
    r = ResidualWave("sidewinding", scale=0.5, yaw_offset=0.1)
    a = np.zeros(RESIDUAL_DIM)
    a[4], a[6] = 1.0, 1.0                           # faster, and the yaw offset
    for sign in (1.0, -1.0):
        r.sign = sign
        base = np.array([0.9, 0.4, 0.5, 1.5708, 5.0 * sign, 0.0])
        R, omega, theta, delta = r.inputs(base, a)
        assert np.all(np.abs(omega) <= 5.0) and np.all(np.sign(omega) == sign)   # clipped at the bound
        assert np.allclose(delta[0::2], 0.1 * sign) and np.allclose(delta[1::2], 0.0)
    r.sign = 1.0
    R, *_ = r.inputs(np.array([0.9, 0.4, 0.5, 1.5708, 5.0, 0.0]), -np.ones(RESIDUAL_DIM))
    assert np.all(R >= 0.0)
    with pytest.raises(ValueError, match="7 values"):
        r.inputs(np.zeros(6), np.zeros(3))
    with pytest.raises(ValueError, match="yaw_offset"):
        ResidualWave("sidewinding", yaw_offset=0.5)


def test_a_scale_per_field_moves_each_field_by_its_own():
    base = np.array([0.2, 0.2, 0.0, 1.5708, 5.0, 0.0])
    r = ResidualWave("lateral_rolling", scale=[0.05, 0.1, 0.0, 0.0, 0.0, 0.0])
    R, omega, theta, delta = r.inputs(base, np.r_[np.ones(RESIDUAL_DIM - 1), 0.0])
    assert np.allclose(R[0::2], 0.2 + 0.05 * 0.75) and np.allclose(R[1::2], 0.2 + 0.1 * 0.75)
    assert np.allclose(omega, 5.0) and np.allclose(delta, 0.0)      # the fields scaled by 0 stay
    for bad in ([0.1] * 5, [0.1, 0.1, 0.1, 0.1, 0.1, 2.0], True, "0.1"):
        with pytest.raises(ValueError, match="residual scale"):
            ResidualWave("lateral_rolling", scale=bad)


def test_a_residual_env_needs_no_touch():
    with pytest.raises(ValueError, match="tactile"):
        make_env({"id": "CobraCPG-v0", "kwargs": {**KW, "tactile": True, "action": "residual"}})


def test_an_offset_moves_the_base_and_the_residual_adds_to_it():
    """offset x0 (a wave search's result, at scale 1) under the learned residual at scale lambda."""
    base = np.array([0.9, 0.4, 0.5, 1.5708, 5.0, 0.0])
    x0 = np.zeros(RESIDUAL_DIM)
    x0[0] = -0.2                                     # R_yaw lowered by 0.2 of its half range
    r = ResidualWave("sidewinding", scale=0.25, offset=x0)
    a = np.zeros(RESIDUAL_DIM)
    R, *_ = r.inputs(base, a)
    assert np.allclose(R[0::2], 0.9 - 0.2 * 0.75)
    a[0] = 1.0
    R, *_ = r.inputs(base, a)
    assert np.allclose(R[0::2], 0.9 + (-0.2 + 0.25) * 0.75)
    with pytest.raises(ValueError, match="offset"):
        ResidualWave("sidewinding", offset=[2.0] * RESIDUAL_DIM)


def test_the_wave_search_writes_its_log_and_a_wave(tmp_path):
    import json
    from cobra_local_nav.learning.wave_search import SearchConfig, load_wave, search
    cfg = SearchConfig(terrain="T1", base_gait="sidewinding", generations=2, popsize=2, episodes=1, episode_time=1.0)
    result = search(cfg, tmp_path, (0, 9), log=lambda *_: None)
    rows = (tmp_path / "search.csv").read_text().splitlines()
    assert len(rows) == 3 and rows[0].startswith("generation,best,mean,preset,start")
    assert len(result["x"]) == RESIDUAL_DIM and all(-1 <= v <= 1 for v in result["x"])
    assert json.loads((tmp_path / "result.json").read_text())["x"] == result["x"]
    assert result["generations_done"] == 2 and not (tmp_path / "result.json.tmp").exists()
    base, x = load_wave(tmp_path / "result.json")
    assert base == "sidewinding" and x.tolist() == result["x"]
    (tmp_path / "bad.json").write_text('{"config": {"base_gait": "sidewinding"}, "x": [3, 0]}')
    with pytest.raises(ValueError, match="7 numbers"):
        load_wave(tmp_path / "bad.json")
    with pytest.raises(ValueError, match="popsize"):
        SearchConfig(popsize=1).check()
    with pytest.raises(ValueError, match="stds"):
        SearchConfig(stds=(1.0, 1.0)).check()


def test_the_wave_search_steps_each_field_by_its_own_factor(tmp_path):
    """stds (cma's CMA_stds): a field given a tiny factor barely moves, the others do."""
    from cobra_local_nav.learning.wave_search import SearchConfig, search
    cfg = SearchConfig(terrain="T1", base_gait="sidewinding", generations=2, popsize=4, episodes=1, episode_time=0.5,
                       sigma0=0.2, stds=(1.0, 1.0, 1e-3, 1.0, 1.0, 1.0, 1.0))
    x = search(cfg, tmp_path, (0, 9), log=lambda *_: None)["x"]
    assert abs(x[2]) < 2e-3 and max(abs(v) for i, v in enumerate(x) if i != 2) > 0.02, x


def test_a_cut_off_wave_search_leaves_a_wave_to_carry_on_from(tmp_path):
    """result.json is written after every generation: a search killed after its first one (here
    by its log, which runs after the write) leaves that generation's wave for ``x0``."""
    import json
    from cobra_local_nav.learning.wave_search import SearchConfig, load_wave, search

    def stop(_):
        raise KeyboardInterrupt
    cfg = SearchConfig(terrain="T1", base_gait="sidewinding", generations=3, popsize=2, episodes=1, episode_time=0.5)
    with pytest.raises(KeyboardInterrupt):
        search(cfg, tmp_path, (0, 9), log=stop)
    base, x = load_wave(tmp_path / "result.json")
    assert base == "sidewinding" and json.loads((tmp_path / "result.json").read_text())["generations_done"] == 1
    assert len((tmp_path / "search.csv").read_text().splitlines()) == 2


def test_a_wave_search_carries_on_from_a_previous_ones_mean(tmp_path):
    """x0: the search starts at a previous wave (its distribution's mean) and logs that wave's
    return beside the preset's on each generation's episodes."""
    import csv
    from cobra_local_nav.learning.wave_search import SearchConfig, search
    x0 = (0.3, -0.2, 0.0, 0.05, -0.3, 0.1, 0.2)
    cfg = SearchConfig(terrain="T1", base_gait="sidewinding", generations=1, popsize=2, episodes=1, episode_time=0.5,
                       sigma0=1e-4, x0=x0)
    x = search(cfg, tmp_path, (0, 9), log=lambda *_: None)["x"]
    assert np.allclose(x, x0, atol=1e-3)
    row = next(csv.DictReader(open(tmp_path / "search.csv")))
    assert row["start"] != row["preset"]               # the start is not the preset here
    with pytest.raises(ValueError, match="x0"):
        SearchConfig(x0=(2.0,) * RESIDUAL_DIM).check()


def test_the_wave_scan_pairs_each_field_with_the_preset(tmp_path):
    from cobra_local_nav.gaits import FIELDS
    from cobra_local_nav.learning.wave_search import SearchConfig, scan
    cfg = SearchConfig(terrain="T1", base_gait="sidewinding", episodes=2, episode_time=1.0)
    rows = scan(cfg, tmp_path, (0, 9), 0.2, log=lambda *_: None)
    assert [r["field"] for r in rows] == [f for f in list(FIELDS) + ["yaw_offset"] for _ in (1, -1)]
    assert [r["x"] for r in rows[:2]] == [0.2, -0.2] and len({r["preset"] for r in rows}) == 1
    assert all(abs(r["return"] - r["preset"] - r["diff"]) < 1e-2 for r in rows)
    assert (tmp_path / "scan.csv").read_text().startswith("field,x,return,preset,diff,sem,z")
    with pytest.raises(ValueError, match="step"):
        scan(cfg, tmp_path, (0, 9), 0.0)


def test_a_wave_search_under_a_trained_gait_moves_its_base_offset(tmp_path):
    """SearchConfig.over: each candidate is the shipped residual gait with x as its base offset,
    its actor on top; "preset" is the gait as shipped, on the episode the evaluation would run it
    (learning.rollout.shipped_worker, the field from the seed within the range). A steered wave
    has no actor to search under, and such a search is not exported as a steered wave."""
    import csv
    from cobra_local_nav.learning.episodes import run_episodes
    from cobra_local_nav.learning.rollout import deterministic, shipped_worker
    from cobra_local_nav.learning.wave_search import SearchConfig, WaveEpisodes, export_offset, export_wave, search
    from cobra_local_nav.library import GaitActor
    cfg = SearchConfig(terrain="T1", generations=1, popsize=2, episodes=1, episode_time=1.0, over="residual_T6")
    result = search(cfg, tmp_path / "a", (0, 9), log=lambda *_: None)
    assert result["config"]["over"] == "residual_T6" and len(result["x"]) == RESIDUAL_DIM
    row = next(csv.DictReader(open(tmp_path / "a" / "search.csv")))
    worker, _ = shipped_worker("residual_T6", "T1", 1.0)
    seed = 1_000_000                                  # generation 0, episode 0 of seed 0: field 0 of (0, 9)
    shipped = run_episodes(worker.env, deterministic(worker), [(seed % 10, seed)])[0]["return"]
    assert float(row["preset"]) == pytest.approx(shipped, abs=1e-3) and row["start"] == row["preset"]
    runner = WaveEpisodes(cfg, (0, 9))
    assert runner.origin.tolist() == [0.0] * RESIDUAL_DIM          # residual_T6 ships with no offset
    moved = runner.returns(np.full(RESIDUAL_DIM, 0.3), [seed])[0]
    assert moved != pytest.approx(shipped) and runner.wave.offset.tolist() == [0.3] * RESIDUAL_DIM
    with pytest.raises(ValueError, match="residual gait"):
        WaveEpisodes(SearchConfig(terrain="T1", over="wave_T5", episode_time=1.0), (0, 9))
    with pytest.raises(ValueError, match="base_offset"):
        export_wave([tmp_path / "a"], tmp_path / "w", "w")
    manifest = export_offset(tmp_path / "a", tmp_path / "spec", "residual_T6_T1")    # the gait, its offset moved
    assert manifest["terrains"] == ["T1"] and manifest["teacher"] == "residual_T6" and manifest["sessions"] == 2
    assert manifest["env"]["kwargs"]["base_offset"] == result["x"] and manifest["steps"] > result["env_steps"]
    assert GaitActor(tmp_path / "spec").residual.offset.tolist() == pytest.approx(result["x"])
    assert (tmp_path / "spec" / "curves.png").stat().st_size > 0
    (tmp_path / "plain").mkdir()
    (tmp_path / "plain" / "result.json").write_text('{"config": {"over": null}}')    # a steered wave's search
    with pytest.raises(ValueError, match="--over"):
        export_offset(tmp_path / "plain", tmp_path / "x", "x")


def test_an_exported_wave_runs_as_its_search_ran_it(tmp_path):
    """train.py wave --export: a chain of searches (the second carried on from the first's mean)
    becomes a policy folder with no network, whose one tensor is the last search's x. /local_nav's
    GaitActor, fed the env's pose, gives each step the CPG inputs that the search's policy sent
    the env. A search that does not carry on from the one before is refused, and a wave's folder
    is no actor to warm-start from."""
    import csv
    from cobra_local_nav.learning.wave_search import SearchConfig, export_wave, load_wave, search, wave_policy
    from cobra_local_nav.library import GaitActor
    from cobra_local_nav.learning.teachers import load_teacher
    from cobra_local_nav.policy_files import PolicyFileError
    first = SearchConfig(terrain="T1", base_gait="lateral_rolling", generations=1, popsize=2, episodes=1,
                         episode_time=0.5, sigma0=0.3)
    a = search(first, tmp_path / "a", (0, 9), log=lambda *_: None)
    second = SearchConfig(**{**first.__dict__, "seed": 1, "x0": tuple(a["x"])})
    b = search(second, tmp_path / "b", (0, 9), log=lambda *_: None)
    assert b["env_steps"] > 0 and b["wall_s"] > 0
    manifest = export_wave([tmp_path / "a", tmp_path / "b"], tmp_path / "wave_T1", "wave_T1")
    assert manifest["episodes"] == 1 * 3 * 1 + 1 * 4 * 1 and manifest["steps"] == a["env_steps"] + b["env_steps"]
    assert [r["search"] for r in csv.DictReader(open(tmp_path / "wave_T1" / "progress.csv"))] == ["0", "1"]
    assert (tmp_path / "wave_T1" / "curves.png").stat().st_size > 0
    gait = GaitActor(tmp_path / "wave_T1")
    _, x = load_wave(tmp_path / "b" / "result.json")
    assert gait.actor is None and np.array_equal(gait.env_action(np.zeros((2, 21))), np.stack([x, x]))
    env = make_env({"id": "CobraCPG-v0", "kwargs": {**KW, "action": "full"}})
    policy = wave_policy("lateral_rolling", x)
    obs, _ = env.reset(seed=3)
    policy.reset()
    gait.reset()
    for _ in range(3):
        sx, sy, _, yaw = env.unwrapped.sim.robot_frame()
        got = np.concatenate(gait.inputs(obs[:21], (sx, sy, yaw, *env.unwrapped.goal_pos[:2])))
        sent = policy(env, obs)
        assert np.allclose(got, sent, atol=1e-6)
        obs, *_ = env.step(sent)
    with pytest.raises(ValueError, match="not carried on"):
        export_wave([tmp_path / "b", tmp_path / "a"], tmp_path / "bad", "bad")
    with pytest.raises(PolicyFileError, match="no actor"):
        load_teacher("wave_T1", env, tmp_path)
    env.close()
