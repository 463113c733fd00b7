"""CobraAdaptive-v0 and the Adaptors' networks on a library of (untrained) gait actors."""

import gymnasium as gym
import numpy as np
import pytest
import torch

import cobra_local_nav.learning  # noqa: F401  (registers CobraCPG-v0, CobraAdaptive-v0)
from cobra_local_nav.networks import DecentralizedAdaptors, joint_taxels
from cobra_local_nav.policy_files import save_policy
from cobra_local_nav.learning.rollout import flatten_obs, make_actor
from cobra_local_nav.networks import SquashedGaussianActor


@pytest.fixture(scope="module")
def library(tmp_path_factory):
    root = tmp_path_factory.mktemp("policies")
    torch.manual_seed(0)
    for i in range(1, 7):
        actor = SquashedGaussianActor(21, 6, (8, 8))
        save_policy(root / f"M{i}", actor.state_dict(),
                    {"name": f"M{i}", "kind": "gait", "terrains": [f"T{i}"], "steps": 1, "seed": 0,
                     "final_eval_return": 0.0, "obs_dim": 21, "act_dim": 6, "hidden": [8, 8],
                     "env": {"kwargs": {"action": "wave"}}})
    return str(root)


def test_onehot_selection_drives_each_joint_from_its_gait(library):
    env = gym.make("CobraAdaptive-v0", library_dir=library, terrain="T1", episode_time=2.0)
    obs, _ = env.reset(seed=0)
    assert obs["tactile"].shape == (10, 207) and obs["state"].shape == (21,)
    sel = np.array([0, 1, 2, 3, 4, 5, 0, 1, 2, 3, 4])
    obs, r, term, trunc, info = env.step(sel)
    assert info["selection"].tolist() == sel.tolist() and np.isfinite(r)
    with pytest.raises(ValueError, match="gait indices"):
        env.step(np.full(11, 6))


def test_softmax_mixing_weights_sum_to_one(library):
    env = gym.make("CobraAdaptive-v0", library_dir=library, terrain="T1", mixing="softmax", episode_time=1.0)
    env.reset(seed=0)
    w = env.get_wrapper_attr("weights")(np.random.default_rng(0).normal(size=66))
    assert w.shape == (6, 11) and w.sum(axis=0) == pytest.approx(np.ones(11))


def test_decentralized_adaptor_sees_only_its_two_links(library):
    env = gym.make("CobraAdaptive-v0", library_dir=library, terrain="T1", episode_time=1.0)
    obs, _ = env.reset(seed=0)
    link = env.unwrapped.sim.layout.link
    groups = joint_taxels(link, 11)
    assert set(link[groups[0][groups[0] >= 0]]) == {0, 1}
    net = make_actor({"kind": "adaptors", "arch": "dec"}, env)
    assert isinstance(net, DecentralizedAdaptors)
    flat = torch.as_tensor(flatten_obs(env.observation_space, obs)).repeat(2, 1)
    flat[1, 21:] = 0.0
    tail = np.flatnonzero(link == 11)                   # a taxel of the tail link: joint 10's only
    flat[1, 21 + 9 * 207 + tail[0]] = 50.0              # in the newest frame
    with torch.no_grad():
        out = net(flat)
    assert out.shape == (2, 11, 6)
    base = net(torch.cat([flat[1:, :21], torch.zeros(1, flat.shape[1] - 21)], 1))
    changed = (out[1] - base[0]).abs().sum(-1) > 1e-7
    assert changed.tolist() == [False] * 10 + [True]
    wide = make_actor({"kind": "adaptors", "arch": "dec", "reach": 1}, env)      # links j - 1 .. j + 2
    assert set(link[wide.idx[wide.idx < 207].numpy()]) == set(range(12))
    with torch.no_grad():
        changed = (wide(flat)[1] - wide(torch.cat([flat[1:, :21], torch.zeros(1, flat.shape[1] - 21)], 1))[0])
    assert ((changed.abs().sum(-1) > 1e-7).tolist()) == [False] * 9 + [True, True]     # link 11: joints 9, 10


def test_library_warmup_holds_one_gait_for_the_whole_body(library):
    """The Adaptors' warm-up: all joints on one gait for warmup_hold steps, then another draw;
    with warmup_noise the joints deviate from it independently."""
    from cobra_local_nav.learning.rollout import RolloutWorker
    spec = {"id": "CobraAdaptive-v0", "kwargs": {"library_dir": library, "terrain": "T1", "episode_time": 20.0}}
    worker = RolloutWorker(spec, {"kind": "adaptors", "arch": "dec"}, seed=0, warmup_noise=0.0, warmup_hold=4)
    acts = worker.collect(12, "library")["batch"]["act"].astype(int)
    assert acts.shape == (12, 11)
    assert all(len(set(row)) == 1 for row in acts)                      # agreement in every step
    gaits = acts[:, 0].reshape(3, 4)
    assert (gaits == gaits[:, :1]).all()                                # held for 4 steps
    noisy = RolloutWorker(spec, {"kind": "adaptors", "arch": "dec"}, seed=0, warmup_noise=0.5, warmup_hold=4)
    acts = noisy.collect(12, "library")["batch"]["act"].astype(int)
    assert any(len(set(row)) > 1 for row in acts) and acts.min() >= 0 and acts.max() <= 5


def test_state_heads_read_the_state_and_no_taxel(library):
    """arch state (networks.StateHeads, an ablation): K heads over the 21-D state; the skin
    changes nothing, the state does. An unknown arch is refused by name."""
    from cobra_local_nav.networks import StateHeads
    env = gym.make("CobraAdaptive-v0", library_dir=library, terrain="T1", episode_time=1.0)
    obs, _ = env.reset(seed=0)
    net = make_actor({"kind": "adaptors", "arch": "state"}, env)
    assert isinstance(net, StateHeads)
    flat = torch.as_tensor(flatten_obs(env.observation_space, obs)).repeat(3, 1)
    flat[1, 21:] += 50.0                               # another skin
    flat[2, 11] += 1.0                                 # another IMU reading
    with torch.no_grad():
        out = net(flat)
    assert out.shape == (3, 11, 6)
    assert (out[0] - out[1]).abs().max() < 1e-6 < (out[0] - out[2]).abs().max()
    with pytest.raises(ValueError, match="arch must be one of"):
        make_actor({"kind": "adaptors", "arch": "ring"}, env)


def test_tilt_switch_warmup_runs_the_switch_with_its_gaits_by_name(library, monkeypatch):
    """warmup tilt_switch: oracle.TiltSwitch, its two gaits named in the env's library: a body
    tilted less than the threshold is on the level gait, past it on the tilted one."""
    from cobra_local_nav.learning import oracle
    from cobra_local_nav.learning.rollout import RolloutWorker
    spec = {"id": "CobraAdaptive-v0", "kwargs": {"library_dir": library, "terrain": "T1", "episode_time": 20.0}}
    switch = {"tilted": "M5", "level": "M2", "threshold_deg": 15.0, "smoothing": 0.0}
    worker = RolloutWorker(spec, {"kind": "adaptors", "arch": "central"}, seed=0, warmup_noise=0.0,
                           warmup_switch=switch)
    monkeypatch.setattr(oracle, "body_tilt", lambda points: 5.0)
    assert (worker.collect(3, "tilt_switch")["batch"]["act"] == 1).all()          # M2, level
    monkeypatch.setattr(oracle, "body_tilt", lambda points: 30.0)
    assert (worker.collect(2, "tilt_switch")["batch"]["act"] == 4).all()          # M5, tilted
    bad = RolloutWorker(spec, {"kind": "adaptors", "arch": "central"}, seed=0, warmup_switch={**switch, "level": "M9"})
    with pytest.raises(ValueError, match="is not in the env's library"):
        bad.collect(1, "tilt_switch")


def test_library_warmup_on_the_softmax_mixing_is_one_hot_logits(library):
    from cobra_local_nav.learning.rollout import RolloutWorker
    spec = {"id": "CobraAdaptive-v0", "kwargs": {"library_dir": library, "terrain": "T1", "episode_time": 20.0,
                                                 "mixing": "softmax"}}
    worker = RolloutWorker(spec, {"kind": "gaussian", "hidden": [8, 8]}, seed=0, warmup_noise=0.0, warmup_hold=4)
    logits = worker.collect(4, "library")["batch"]["act"].reshape(4, 11, 6)
    assert set(np.unique(logits)) == {-1.0, 1.0} and (logits.max(-1) == 1.0).all()
    assert (logits.argmax(-1) == logits[0, 0].argmax()).all()          # one gait, whole body, held


def test_shared_phase_with_one_gait_everywhere_is_the_independent_bank(library):
    """With every joint on one gait the shared phase changes nothing; with a mixture it does."""
    rewards = {}
    for phase in ("independent", "shared"):
        env = gym.make("CobraAdaptive-v0", library_dir=library, terrain="T1", episode_time=3.0, phase=phase)
        env.reset(seed=0)
        rewards[phase] = [env.step(np.full(11, 2))[1] for _ in range(4)]
        rewards[phase, "mix"] = [env.step(np.array([0, 1] * 5 + [0]))[1] for _ in range(2)]
        assert env.get_wrapper_attr("bank").phase == phase
    assert rewards["independent"] == pytest.approx(rewards["shared"], rel=1e-6)     # to rounding
    assert rewards["independent", "mix"] != rewards["shared", "mix"]
    with pytest.raises(ValueError, match="phase"):
        gym.make("CobraAdaptive-v0", library_dir=library, terrain="T1", phase="locked")


def test_tactile_force_is_the_skins_link_forces_and_dec_reads_only_its_two_links(library):
    """tactile_force: each history frame's resultant contact force per link (contact.LinkForces of
    the frame's taxels); on flat T1 the body lies on it, so the skin's resultant is nearly
    vertical. decSAC's actor reads its own two links' forces and no other's."""
    from cobra_local_nav.contact import LinkForces, tilt_deg
    env = gym.make("CobraAdaptive-v0", library_dir=library, terrain="T1", episode_time=2.0, tactile_force=True)
    obs, _ = env.reset(seed=0)
    obs, *_ = env.step(np.zeros(11, np.int64))
    base = env.unwrapped
    force = obs["tactile_force"]
    assert force.shape == (10, 12, 3) and obs["tactile"].shape == (10, 207)
    layout = base.sim.skin.layout
    want = LinkForces(layout.ring, layout.link)(base.sim.taxel_positions(), base._tactile)
    np.testing.assert_allclose(force[-1], want, rtol=1e-5, atol=1e-4)           # the newest frame: now
    total = force.sum(axis=(0, 1))
    assert total[2] > 0 and float(tilt_deg(total)) < 10.0
    flat = flatten_obs(env.observation_space, obs)
    assert flat.shape == (21 + 10 * 207 + 10 * 12 * 3,)
    np.testing.assert_array_equal(flat[-360:].reshape(10, 12, 3), force)        # after the taxels
    net = make_actor({"kind": "adaptors", "arch": "dec"}, env)
    x = torch.as_tensor(flat).repeat(2, 1)
    x[1, -360:].view(10, 12, 3)[:, 7] += torch.tensor([30.0, 0.0, 5.0])          # link 7 leans hard
    with torch.no_grad():
        out = net(x)
    changed = (out[1] - out[0]).abs().sum(-1) > 1e-7
    assert changed.tolist() == [j in (6, 7) for j in range(11)]                 # joints 6 and 7 only
    wide = make_actor({"kind": "adaptors", "arch": "dec", "reach": 2}, env)      # links j - 2 .. j + 3
    with torch.no_grad():
        out = wide(x)
    assert ((out[1] - out[0]).abs().sum(-1) > 1e-7).tolist() == [j in range(4, 10) for j in range(11)]
    central = make_actor({"kind": "adaptors", "arch": "central"}, env)
    with torch.no_grad():
        assert (central(x)[1] - central(x)[0]).abs().max() > 1e-6               # the centralized one reads it too


def test_the_skin_switch_reads_the_last_steps_link_forces(library):
    """TiltSwitch(source="skin"): the tilt of the whole skin's resultant over the last policy
    step's frames; a step that felt nothing keeps the last tilt."""
    from cobra_local_nav.learning.oracle import TiltSwitch, skin_tilt
    env = gym.make("CobraAdaptive-v0", library_dir=library, terrain="T1", episode_time=2.0)
    env.reset(seed=0)
    inner = env.unwrapped
    wrapper = env
    while not hasattr(wrapper, "forces"):
        wrapper = wrapper.env
    assert wrapper.frames_per_step == 5
    frames = np.zeros((10, 12, 3), np.float32)
    frames[-5:, 2] = [0.0, 0.0, 10.0]
    frames[-5:, 4] = [10.0, 0.0, 0.0]                  # 45 degrees in all
    frames[:5, 4] = [100.0, 0.0, 0.0]                  # older than the last step: not read
    wrapper.forces.fill(0.0)
    for f in frames:
        wrapper.forces.push(f.ravel())
    assert skin_tilt(env) == pytest.approx(45.0)
    switch = TiltSwitch(tilted=4, level=5, threshold_deg=30.0, smoothing=0.0, source="skin")
    assert (switch(env, None) == 4).all()
    per_joint = skin_tilt(env, per_joint=True)                                 # links j and j + 1
    assert np.isnan(per_joint[[0, 5, 10]]).all() and per_joint[[1, 2]] == pytest.approx([0.0, 0.0])
    assert per_joint[[3, 4]] == pytest.approx([90.0, 90.0])
    wide = skin_tilt(env, per_joint=True, reach=1)                              # links j - 1 .. j + 2
    assert wide[:6] == pytest.approx([0.0, 0.0, 45.0, 45.0, 90.0, 90.0]) and np.isnan(wide[6:]).all()
    assert skin_tilt(env, per_joint=True, reach=11) == pytest.approx(np.full(11, 45.0))   # the whole skin
    joints = TiltSwitch(tilted=4, level=5, threshold_deg=30.0, smoothing=0.0, source="skin_joint")
    assert joints(env, None).tolist() == [5, 5, 5, 4, 4, 5, 5, 5, 5, 5, 5]         # each joint its own links
    wrapper.forces.fill(0.0)
    assert skin_tilt(env) is None and (switch(env, None) == 4).all()           # nothing felt: the last tilt
    assert joints(env, None).tolist() == [5, 5, 5, 4, 4, 5, 5, 5, 5, 5, 5]
    assert inner.sim.n_joints == 11
    with pytest.raises(ValueError, match="source one of"):
        TiltSwitch(0, 1, source="map")
    with pytest.raises(ValueError, match="reach"):
        TiltSwitch(0, 1, source="skin", reach=1)                               # the whole skin has no reach
