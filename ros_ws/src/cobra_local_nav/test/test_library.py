import numpy as np
import pytest
import torch

from cobra_local_nav.gaits import get_gait
from cobra_local_nav.policy_files import PolicyFileError, save_policy
from cobra_local_nav.networks import SquashedGaussianActor
from cobra_local_nav.library import GaitActor, check_library, library_sha256, load_library
from cobra_local_nav.learning.teachers import load_teacher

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


def cpg_env(action):
    import gymnasium as gym
    import cobra_local_nav.learning  # noqa: F401  (registers CobraCPG-v0, CobraAdaptive-v0)
    return gym.make("CobraCPG-v0", tactile=False, action=action, terrain="T1", episode_time=2.0)


def same_weights(a, b):
    return all(torch.equal(x, y) for x, y in zip(a.state_dict().values(), b.state_dict().values()))


def test_a_library_gait_teaches_only_an_env_of_its_own_observation_and_action(tmp_path):
    actor = ship(tmp_path, "M4", 6, "wave")
    assert same_weights(load_teacher("M4", cpg_env("wave"), tmp_path), actor)
    with pytest.raises(PolicyFileError, match="'wave' action, this env has 21-D and 'full'"):
        load_teacher("M4", cpg_env("full"), tmp_path)
    with pytest.raises(PolicyFileError, match="not a shipped gait"):
        load_teacher("cpg", cpg_env("wave"), tmp_path)


def test_a_residual_gait_teaches_only_a_residual_of_the_same_base(tmp_path):
    """A residual action means something only over its base: residual_T1 (over sidewinding)
    starts a gait for another terrain over the same base, never over another."""
    import gymnasium as gym
    from cobra_local_nav.learning.teachers import gait_teachers
    kwargs = {"action": "residual", "base_gait": "sidewinding", "residual_scale": 0.25, "yaw_offset": 0.1}
    env = gym.make("CobraCPG-v0", tactile=False, terrain="T2", episode_time=2.0, **kwargs)
    obs_dim, act_dim = env.observation_space.shape[0], env.action_space.shape[0]
    actor = SquashedGaussianActor(obs_dim, act_dim, (8, 8))
    save_policy(tmp_path / "residual_T1", actor.state_dict(),
                {**BASE, "name": "residual_T1", "obs_dim": obs_dim, "act_dim": act_dim,
                 "env": {"kwargs": {**kwargs, "terrain": "T1"}}})
    ship(tmp_path, "cpg", 6, "wave")
    (tmp_path / "cpg" / "manifest.json").write_text((tmp_path / "cpg" / "manifest.json").read_text()
                                                    .replace('"kind": "gait"', '"kind": "cpg"'))
    assert gait_teachers(tmp_path) == ("residual_T1",)
    assert same_weights(load_teacher("residual_T1", env, tmp_path), actor)
    other = gym.make("CobraCPG-v0", tactile=False, terrain="T3", episode_time=2.0,
                     **{**kwargs, "base_gait": "lateral_rolling"})
    with pytest.raises(PolicyFileError, match="another base .*base_gait 'sidewinding' vs 'lateral_rolling'"):
        load_teacher("residual_T1", other, tmp_path)


def test_the_curriculum_starts_from_a_library_gait_and_its_warmup_follows_it(tmp_path, monkeypatch):
    """warmup: M<i> (the curriculum's next round): the warm-up acts as that gait's
    deterministic actor (no noise here), and the learner's actor starts as a copy of it."""
    import cobra_local_nav.library as library
    from cobra_local_nav.learning.rollout import RolloutWorker
    from cobra_local_nav.networks import act
    from cobra_local_nav.learning.trainer import TrainConfig, train
    actor = ship(tmp_path, "M4", 6, "wave")
    monkeypatch.setattr(library, "policies_dir", lambda: tmp_path)
    spec = {"id": "CobraCPG-v0", "kwargs": {"tactile": False, "action": "wave", "terrain": "T1", "episode_time": 2.0}}
    worker = RolloutWorker(spec, {"kind": "gaussian", "hidden": [8, 8]}, seed=0, warmup_noise=0.0)
    batch = worker.collect(5, "M4")["batch"]
    assert batch["act"] == pytest.approx(np.stack([act(actor, o, deterministic=True) for o in batch["obs"]]), abs=1e-6)
    cfg = TrainConfig.from_dict({"total_steps": 10, "start_steps": 20, "warmup": "M4", "chunk": 10,
                                 "eval_episodes": 1, "sac": {"hidden": [8, 8]}})
    result = train(tmp_path / "run", spec, cfg, progress=False)     # ends inside the warm-up: no update
    assert same_weights(result["sac"].actor, actor)
    assert result["counters"]["best_step"] == 0                     # the starting gait was a candidate


def test_adaptors_refuse_a_gait_library_they_were_not_trained_over(tmp_path):
    for name in ("M1", "M2"):
        ship(tmp_path, name, 6, "wave")
    lib = load_library(["M1", "M2"], tmp_path)
    manifest = {"name": "adaptive", "library_sha256": library_sha256(lib)}
    check_library(manifest, lib)                                        # the same gaits: fine
    ship(tmp_path, "M2", 6, "wave")                                     # M2 retrained
    with pytest.raises(PolicyFileError, match=r"another gait library \(M2 differ"):
        check_library(manifest, load_library(["M1", "M2"], tmp_path))
    with pytest.raises(PolicyFileError, match="library_sha256"):
        check_library({"name": "adaptive"}, lib)


def test_cobra_policies_names_another_policies_folder(tmp_path, monkeypatch):
    from cobra_local_nav import library
    ship(tmp_path, "M1", 6, "wave")
    monkeypatch.setenv(library.POLICIES_ENV, str(tmp_path))
    assert library.policies_dir() == tmp_path
    assert load_library(["M1"])[0].name == "M1"
    monkeypatch.setenv(library.POLICIES_ENV, str(tmp_path / "missing"))
    with pytest.raises(PolicyFileError, match="COBRA_POLICIES"):
        library.policies_dir()


def test_linked_policies_runs_a_policy_not_shipped_beside_the_shipped_ones(tmp_path, monkeypatch):
    from cobra_local_nav import library
    shipped, ours, linked = tmp_path / "shipped", tmp_path / "ours", tmp_path / "linked"
    for folder in (shipped, ours, linked):
        folder.mkdir()
    ship(shipped, "M1", 6, "wave")
    ship(shipped, "M2", 6, "wave")
    ship(ours, "M2", 6, "wave")
    monkeypatch.setenv(library.POLICIES_ENV, str(shipped))
    assert library.linked_policies(linked, {"M2": ours / "M2", "M7": ours / "M2"}) == linked
    assert {f.name: f.resolve() for f in linked.iterdir()} == {"M1": shipped / "M1", "M2": ours / "M2",
                                                              "M7": ours / "M2"}


def test_a_residual_gait_actor_runs_as_its_training_env_does(tmp_path):
    """A residual library gait (action: residual) gives /local_nav the CPG inputs its env
    computed in training: the steered base from the pose and goal, plus the actor's correction."""
    from cobra_local_nav.learning.rollout import make_env
    from cobra_local_nav.networks import act
    from cobra_local_nav.residual import RESIDUAL_DIM
    kwargs = {"tactile": False, "terrain": "T1", "episode_time": 2.0, "action": "residual", "base_gait": "lateral_rolling",
              "residual_scale": 0.3, "yaw_offset": 0.05}
    actor = SquashedGaussianActor(23, RESIDUAL_DIM, (8, 8))
    save_policy(tmp_path / "M1", actor.state_dict(), {**BASE, "obs_dim": 23, "name": "M1", "act_dim": RESIDUAL_DIM,
                                                     "env": {"id": "CobraCPG-v0", "kwargs": kwargs}})
    gait = GaitActor(tmp_path / "M1")
    env = make_env({"id": "CobraCPG-v0", "kwargs": kwargs})
    obs, _ = env.reset(seed=4)
    cpg = env.get_wrapper_attr("residual")
    x, y, _, yaw = env.unwrapped.sim.robot_frame()
    gx, gy = env.unwrapped.goal_pos[:2]
    with pytest.raises(ValueError, match="pose"):
        gait.inputs(obs[:21])
    got = gait.inputs(obs[:21], (x, y, yaw, gx, gy))
    want = cpg.inputs(env.get_wrapper_attr("_base_wave"), act(actor, obs, deterministic=True))
    for g, w in zip(got, want):
        assert np.allclose(g, w)


def test_a_library_gait_learns_its_direction_only_from_the_steps_it_drove(tmp_path):
    """GaitLibrary (the Adaptors' core, in CobraAdaptive-v0 and /local_nav alike): the steering
    of a residual gait adds the last step's sideways motion to its evidence only where at
    least half the joints followed that gait; the motion another gait made is not its own."""
    from cobra_local_nav.library import GaitLibrary
    from cobra_local_nav.residual import RESIDUAL_DIM
    for name in ("A", "B"):
        save_policy(tmp_path / name, SquashedGaussianActor(23, RESIDUAL_DIM, (8, 8)).state_dict(),
                    {**BASE, "obs_dim": 23, "name": name, "act_dim": RESIDUAL_DIM,
                     "env": {"kwargs": {"action": "residual", "base_gait": "sidewinding"}}})
    lib = GaitLibrary(load_library(["A", "B"], tmp_path))
    a, b = (g.residual.steer for g in lib.gaits)
    state, goal = np.zeros(21), (0.0, 3.0)
    R, omega, theta, delta = lib.inputs(state, (0.0, 0.0, 0.0, *goal))
    assert R.shape == (2, 11) and theta.shape == (2, 10)
    lib.followed([0] * 6 + [1] * 5)                 # A drove: six of the eleven joints
    before = (a.evidence, b.evidence)
    lib.inputs(state, (0.0, 0.2, 0.0, *goal))      # the body moved 0.2 m to its left
    assert a.evidence != before[0] and b.evidence == before[1]
    lib.followed([1] * 11)
    lib.inputs(state, (0.0, 0.4, 0.0, *goal))
    assert b.evidence != before[1]
    lib.reset()
    assert lib.selection is None and lib.gaits[0].residual.steer.evidence == pytest.approx(1e-3, abs=1e-3)
