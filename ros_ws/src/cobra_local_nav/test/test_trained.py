"""The trained policies as /local_nav runs them: the state they are fed equals the env's, and
the gait policies and the Adaptors answer well-formed decisions (on untrained weights)."""

import numpy as np
import pytest
import torch

import cobra_local_nav.trained as trained
from cobra_local_nav.learning.cpg_env import make_cpg_env
from cobra_local_nav.networks import DecentralizedAdaptors, joint_taxels
from cobra_local_nav.policy_files import save_policy
from cobra_local_nav.networks import SquashedGaussianActor
from cobra_local_nav.policy_registry import PolicyError, make_policy
from cobra_sim import mdp

GAIT = {"kind": "gait", "steps": 1, "seed": 0, "final_eval_return": 0.0, "obs_dim": 21, "act_dim": 6,
        "hidden": [8, 8], "env": {"kwargs": {"action": "wave"}}}


@pytest.fixture
def shipped(tmp_path, monkeypatch):
    torch.manual_seed(0)
    for i in range(1, 7):
        save_policy(tmp_path / f"M{i}", SquashedGaussianActor(21, 6, (8, 8)).state_dict(),
                    {**GAIT, "name": f"M{i}", "terrains": [f"T{i}"]})
    from cobra_sim.params import load_robot_params
    from cobra_sim.tactile import TaxelLayout
    from cobra_local_nav.library import library_sha256, load_library
    link = TaxelLayout.from_params(load_robot_params()).link
    gaits = library_sha256(load_library(folder=tmp_path))              # what the Adaptors choose among
    save_policy(tmp_path / "adaptive", DecentralizedAdaptors(joint_taxels(link, 11), 10, 207, 6).state_dict(),
                {"name": "adaptive", "kind": "adaptors", "terrains": ["P1"], "steps": 1, "seed": 0,
                 "final_eval_return": 0.0, "obs_dim": 2091, "act_dim": 11, "hidden": [],
                 "actor": {"kind": "adaptors", "arch": "dec"}, "env": {"kwargs": {}}, "library_sha256": gaits})
    monkeypatch.setattr(trained, "policies_dir", lambda: tmp_path)
    import cobra_local_nav.library as library
    monkeypatch.setattr(library, "policies_dir", lambda: tmp_path)
    return tmp_path


def test_the_node_side_state_is_the_env_state():
    env = make_cpg_env(tactile=False, terrain="T2", action="wave")
    obs, _ = env.reset(seed=3)
    for _ in range(3):
        obs, *_ = env.step(np.array([0.9, 0.4, 0.5, 1.57, 5.0, 0.0], np.float32))
    base = env.unwrapped
    x, y, z, yaw = base.sim.robot_frame()
    imu = base.sim.data.sensordata[base.sim._imu_slices["imu_orientation"]]
    nav = trained.NavObservation(x, y, z, yaw, base.goal_pos[0], base.goal_pos[1], mdp.quat_yaw(base.goal_quat),
                                 base.sim.joint_positions(), imu, np.zeros((50, 207)))
    state = nav.state()
    keep = [i for i in range(21) if i != 16]          # 16: the goal's height (the node takes the robot's)
    assert state[keep] == pytest.approx(obs[keep], abs=1e-5)


def test_taxel_history_takes_the_newest_frames_every_kth():
    tac = np.arange(50)[:, None] * np.ones((1, 207))
    nav = trained.NavObservation(0, 0, 0, 0, 1, 0, 0, np.zeros(11), np.array([1.0, 0, 0, 0]), tac)
    assert nav.taxels(10, 5)[:, 0].tolist() == [4, 9, 14, 19, 24, 29, 34, 39, 44, 49]
    short = trained.NavObservation(0, 0, 0, 0, 1, 0, 0, np.zeros(11), np.array([1.0, 0, 0, 0]), tac[:3])
    assert short.taxels(4, 1)[:, 0].tolist() == [0, 0, 1, 2]


def test_gait_and_adaptive_policies_decide(shipped):
    nav = trained.NavObservation(0, 0, 0.05, 0.3, 2.0, -1.0, 0.0, np.zeros(11), np.array([1.0, 0, 0, 0]),
                                 np.random.default_rng(0).uniform(0, 5, (50, 207)))
    d = make_policy("M3").decide(nav)
    assert d.R.shape == (1, 11) and d.gait_selection.tolist() == [2] * 11
    d = make_policy("adaptive").decide(nav)
    assert d.R.shape == (6, 11) and d.theta.shape == (6, 10)
    assert d.rows.min() >= 0 and d.rows.max() <= 5 and d.gait_selection.tolist() == d.rows.tolist()


def test_rj_answers_joint_targets_inside_the_range_every_0_1_s(shipped):
    save_policy(shipped / "rj", SquashedGaussianActor(21, 11, (8, 8)).state_dict(),
                {**GAIT, "name": "rj", "terrains": ["T1"], "kind": "baseline", "act_dim": 11,
                 "env": {"id": "CobraJoint-v0", "kwargs": {"policy_dt": 0.1}}})
    policy = make_policy("rj")
    nav = trained.NavObservation(0, 0, 0.05, 0.3, 2.0, -1.0, 0.0, np.zeros(11), np.array([1.0, 0, 0, 0]),
                                 np.zeros((0, 207)))
    d = policy.decide(nav)
    assert policy.period == 0.1 and d.targets.shape == (11,) and np.abs(d.targets).max() <= 1.5708


def test_missing_corrupt_and_unrunnable_policies_are_refused(shipped):
    with pytest.raises(PolicyError, match="tac.*missing"):
        make_policy("tac")
    with pytest.raises(PolicyError, match="rj.*missing"):
        make_policy("rj")
    save_policy(shipped / "rj", SquashedGaussianActor(21, 6, (8, 8)).state_dict(),    # a gait, not targets
                {**GAIT, "name": "rj", "terrains": ["T1"], "kind": "baseline", "env": {"id": "CobraCPG-v0", "kwargs": {}}})
    with pytest.raises(PolicyError, match="not a joint-target actor"):
        make_policy("rj")
    (shipped / "M1" / "weights.safetensors").write_bytes(b"garbage")
    with pytest.raises(PolicyError, match="checksum"):
        make_policy("M1")
    with pytest.raises(PolicyError, match="M1"):          # the Adaptors need the whole library
        make_policy("adaptive")


def test_adaptors_over_a_retrained_library_are_refused(shipped):
    save_policy(shipped / "M2", SquashedGaussianActor(21, 6, (8, 8)).state_dict(),
                {**GAIT, "name": "M2", "terrains": ["T2"]})          # M2 retrained after the Adaptors
    with pytest.raises(PolicyError, match=r"another gait library \(M2 differ"):
        make_policy("adaptive")


def test_a_waypoint_beyond_the_training_goals_is_shown_at_their_distance_on_its_bearing(shipped):
    from cobra_local_nav.observation import NavObservation
    far = NavObservation(1.0, 2.0, 0.1, 0.3, 1.0 + 6.0, 2.0 + 8.0, 0.7, np.zeros(11),
                         np.array([1.0, 0, 0, 0]), np.zeros((50, 207), np.float32))
    seen = far.within(4.0)
    assert np.hypot(seen.goal_x - 1.0, seen.goal_y - 2.0) == pytest.approx(4.0)
    assert (seen.goal_x - 1.0, seen.goal_y - 2.0) == pytest.approx((2.4, 3.2))       # same bearing
    assert seen.goal_yaw == far.goal_yaw and far.within(20.0) is far                # near goals as they are
    for name in ("M3", "adaptive"):
        policy = make_policy(name)
        assert policy.horizon == 4.0                    # CobraTerrainEnv's goal_distance (2, 4): what it saw
        a, b = policy.decide(far), policy.decide(seen)
        assert np.array_equal(a.gait_selection, b.gait_selection) and np.allclose(a.R, b.R)
        assert np.allclose(a.omega, b.omega) and np.allclose(a.delta, b.delta)


def node_observation(env) -> "trained.NavObservation":
    """What /local_nav is given (pose, goal, joints, IMU; no touch) of the env's robot now."""
    base = env.unwrapped
    x, y, z, yaw = base.sim.robot_frame()
    imu = base.sim.data.sensordata[base.sim._imu_slices["imu_orientation"]]
    return trained.NavObservation(x, y, z, yaw, base.goal_pos[0], base.goal_pos[1], mdp.quat_yaw(base.goal_quat),
                                  base.sim.joint_positions(), imu, np.zeros((50, 207)))


@pytest.mark.parametrize("name", ["residual_T1", "residual_T2", "residual_T4", "residual_T6"])
def test_a_shipped_residual_gait_runs_as_it_was_trained(name):
    """A shipped residual gait (residual_T1 over steered sidewinding; residual_T2, T4 and T6,
    residual_T1 fine-tuned there): /local_nav's policy, fed the env's pose, answers each step the CPG
    inputs that CobraCPG-v0 (with the manifest's env kwargs: its base, offsets and scale)
    applied for the same actor, the steering's choice of direction included. The node takes
    the robot's height as the goal's (test_the_node_side_state_is_the_env_state), so the env's
    actor is given the node's goal height too: then both sides agree to float precision."""
    import json
    from cobra_local_nav.learning.episodes import actor_policy
    from cobra_local_nav.library import GaitActor
    policy = make_policy(name)
    folder = trained.policies_dir() / name
    kwargs = json.loads((folder / "manifest.json").read_text())["env"]["kwargs"]
    env = make_cpg_env(**{**{k: v for k, v in kwargs.items() if k != "terrain_seeds"}, "terrain_seed": 100000,
                          "episode_time": 3.0})
    act = actor_policy(GaitActor(folder).actor)
    obs, _ = env.reset(seed=30000)
    for _ in range(4):
        nav = node_observation(env)
        d = policy.decide(nav)
        seen = np.array(obs, dtype=np.float32)
        seen[16] = nav.state()[16]                   # the goal's height, as the node has it
        obs, *_ = env.step(act(env, seen))
        cpg = env.cpg
        for field in ("R", "omega", "theta", "delta"):
            assert np.asarray(getattr(d, field))[0] == pytest.approx(getattr(cpg, field), abs=1e-5), field


@pytest.mark.parametrize("name", ["wave_T3", "wave_T5", "sidewave_T3"])
def test_a_shipped_wave_runs_as_its_search_ran_it(name):
    """A shipped steered wave (a CMA-ES wave of a steered preset, no network): /local_nav's
    policy, fed the env's pose, answers each step the CPG inputs that the search's policy
    (wave_search.wave_policy over the search's result) sent CobraCPG-v0."""
    import csv
    import json
    from cobra_local_nav.cpg import split_action
    from cobra_local_nav.learning.wave_search import wave_policy
    folder = trained.policies_dir() / name
    manifest = json.loads((folder / "manifest.json").read_text())
    last = manifest["searches"][-1]
    assert manifest["env"]["kwargs"]["action"] == "steered_wave" and manifest["hidden"] == []
    assert len(list(csv.DictReader(open(folder / "progress.csv")))) == sum(r["generations_done"] for r in manifest["searches"])
    policy = make_policy(name)
    env = make_cpg_env(tactile=False, action="full", terrain=manifest["terrains"][0], terrain_seed=100000, episode_time=3.0)
    search = wave_policy(last["base_gait"], policy.actor.wave)
    obs, _ = env.reset(seed=30000)
    search.reset()
    for _ in range(4):
        d = policy.decide(node_observation(env))
        sent = search(env, obs)
        for field, w in zip(("R", "omega", "theta", "delta"), split_action(sent)):
            assert np.asarray(getattr(d, field))[0] == pytest.approx(w, abs=1e-5), field
        obs, *_ = env.step(sent)


def test_adaptors_with_link_forces_read_them_from_the_tactile_points(shipped):
    """A policy trained with tactile_force reads, after the taxels, each picked frame's resultant
    contact force per link, computed from the frame's taxel positions and forces as in
    CobraAdaptive-v0 (contact.LinkForces); without positions it reads no force."""
    from cobra_local_nav.contact import LinkForces
    from cobra_sim.params import load_robot_params
    from cobra_sim.tactile import TaxelLayout
    from cobra_local_nav.library import library_sha256, load_library
    layout = TaxelLayout.from_params(load_robot_params())
    net = DecentralizedAdaptors(joint_taxels(layout.link, 11), 10, 207, 6, force=True)
    save_policy(shipped / "adaptive_force", net.state_dict(),
                {"name": "adaptive_force", "kind": "adaptors", "terrains": ["P1"], "steps": 1, "seed": 0,
                 "final_eval_return": 0.0, "obs_dim": 2451, "act_dim": 11, "hidden": [],
                 "actor": {"kind": "adaptors", "arch": "dec"}, "env": {"kwargs": {"tactile_force": True}},
                 "library_sha256": library_sha256(load_library(folder=shipped))})
    policy = trained.AdaptivePolicy("adaptive_force")
    seen = []
    real = policy.net
    policy.net = lambda x: (seen.append(x[0].numpy().copy()), real(x))[1]
    rng = np.random.default_rng(0)
    tac = rng.uniform(0, 5, (50, 207)).astype(np.float32)
    xyz = (layout.local_positions()[None] + rng.normal(0, 1e-3, (50, 207, 3))).astype(np.float32)
    nav = trained.NavObservation(0, 0, 0, 0, 1, 0, 0, np.zeros(11), np.array([1.0, 0, 0, 0]), tac, xyz)
    policy.decide(nav)
    assert seen[-1].shape == (2451,)
    lf = LinkForces(layout.ring, layout.link)
    want = np.stack([lf(xyz[k], tac[k]) for k in range(4, 50, 5)])               # the frames taxels() picks
    np.testing.assert_allclose(seen[-1][-360:].reshape(10, 12, 3), want, rtol=1e-5, atol=1e-5)
    np.testing.assert_array_equal(seen[-1][21:2091].reshape(10, 207), nav.taxels(10, 5))
    policy.decide(trained.NavObservation(0, 0, 0, 0, 1, 0, 0, np.zeros(11), np.array([1.0, 0, 0, 0]), tac))
    assert not seen[-1][-360:].any()


def test_the_stack_default_is_the_shipped_centralized_adaptor_and_it_reads_touch():
    """config/local_nav.yaml's policy is ``sac``: one centralized Adaptor over the new library
    that reads the links' contact forces. Fed one frame of skin pressed from below, then the
    same skin pressed from the side, it is given different inputs (the forces' tilt), and
    each decision names one library gait per joint."""
    import json
    import yaml
    from cobra_local_nav.library import NEXT_LIBRARY
    from cobra_local_nav.resources import config_path
    from cobra_sim.params import load_robot_params
    from cobra_sim.tactile import TaxelLayout
    default = yaml.safe_load(config_path("local_nav.yaml").read_text())["local_nav"]["ros__parameters"]["policy"]
    assert default == "sac"
    manifest = json.loads((trained.policies_dir() / "sac" / "manifest.json").read_text())
    kwargs = manifest["env"]["kwargs"]
    assert manifest["actor"]["arch"] == "central" and kwargs["tactile_force"] and tuple(kwargs["library"]) == NEXT_LIBRARY
    policy = make_policy("sac")                       # refused if the installed gaits are not the ones it chose among
    assert len(policy.library) == len(NEXT_LIBRARY) and policy.link_forces is not None
    seen = []
    real = policy.net
    policy.net = lambda x: (seen.append(x[0].numpy().copy()), real(x))[1]
    layout = TaxelLayout.from_params(load_robot_params())
    xyz = np.repeat(layout.local_positions()[None], 50, 0).astype(np.float32)
    below = np.where(xyz[..., 2] < xyz[..., 2].mean(), 2.0, 0.0).astype(np.float32)    # the lower taxels
    side = np.where(xyz[..., 1] < xyz[..., 1].mean(), 2.0, 0.0).astype(np.float32)     # one flank's
    for tac in (below, side):
        nav = trained.NavObservation(0, 0, 0.05, 0.0, 3.0, 0.0, 0.0, np.zeros(11), np.array([1.0, 0, 0, 0]), tac, xyz)
        d = policy.decide(nav)
        assert d.gait_selection.shape == (11,) and set(d.gait_selection.tolist()) <= set(range(len(NEXT_LIBRARY)))
    assert seen[0].shape == seen[1].shape == (manifest["obs_dim"],)
    assert not np.allclose(seen[0][-360:], seen[1][-360:])         # the links' forces differ


def test_a_decsac_policy_with_a_reach_loads_its_wider_actor_and_a_bad_reach_is_a_policy_error(shipped):
    """A manifest's actor ``reach`` (joint j reads links j - r .. j + 1 + r) rebuilds that actor;
    a reach the Adaptors cannot take is the policy file's error, with its name."""
    from cobra_sim.params import load_robot_params
    from cobra_sim.tactile import TaxelLayout
    from cobra_local_nav.library import library_sha256, load_library
    layout = TaxelLayout.from_params(load_robot_params())
    net = DecentralizedAdaptors(joint_taxels(layout.link, 11, 1), 10, 207, 6, force=True, reach=1)
    manifest = {"name": "adaptive_wide", "kind": "adaptors", "terrains": ["P1"], "steps": 1, "seed": 0,
                "final_eval_return": 0.0, "obs_dim": 2451, "act_dim": 11, "hidden": [],
                "actor": {"kind": "adaptors", "arch": "dec", "reach": 1}, "env": {"kwargs": {"tactile_force": True}},
                "library_sha256": library_sha256(load_library(folder=shipped))}
    save_policy(shipped / "adaptive_wide", net.state_dict(), manifest)
    policy = trained.AdaptivePolicy("adaptive_wide")
    assert policy.net.reach == 1
    nav = trained.NavObservation(0, 0, 0, 0, 1, 0, 0, np.zeros(11), np.array([1.0, 0, 0, 0]),
                                 np.zeros((50, 207), np.float32))
    assert policy.decide(nav).gait_selection.shape == (11,)
    save_policy(shipped / "adaptive_bad", net.state_dict(),
                {**manifest, "name": "adaptive_bad", "actor": {"kind": "adaptors", "arch": "dec", "reach": -1}})
    with pytest.raises(trained.PolicyFileError, match="adaptive_bad.*reach"):
        trained.AdaptivePolicy("adaptive_bad")
