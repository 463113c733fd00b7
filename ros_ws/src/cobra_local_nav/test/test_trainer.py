"""The training loop's selection: which actors are evaluated as candidates for shipping."""

import pytest

from cobra_local_nav.learning import trainer
from cobra_local_nav.learning.trainer import TrainConfig, actor_spec, train

SPEC = {"id": "CobraCPG-v0", "kwargs": {"tactile": False, "action": "wave", "terrain": "T1", "episode_time": 2.0}}


def evaluations(tmp_path, monkeypatch, **cfg) -> list[int]:
    """The learner's update count at each selection evaluation of a tiny run."""
    calls, real = [], trainer.Workers.selection_returns
    sacs = []
    real_make = trainer.make_learner

    def make(*a, **k):
        sacs.append(real_make(*a, **k))
        return sacs[-1]

    def record(self, seeds):
        calls.append(sacs[0].updates)
        return real(self, seeds)
    monkeypatch.setattr(trainer, "make_learner", make)
    monkeypatch.setattr(trainer.Workers, "selection_returns", record)
    base = {"total_steps": 30, "start_steps": 20, "chunk": 10, "eval_episodes": 1, "eval_every": 100_000,
            "checkpoint_every": 100_000, "sac": {"hidden": [8, 8], "batch_size": 8}}
    train(tmp_path / "run", SPEC, TrainConfig.from_dict({**base, **cfg}), progress=False)
    return calls


def test_the_clone_of_the_teacher_is_a_selection_candidate(tmp_path, monkeypatch):
    """A cloned warm start is evaluated before the first SAC update (it may be the best
    actor: the fine-tuning can lose it), then the end of the run."""
    calls = evaluations(tmp_path, monkeypatch, warmup="scripted_sidewinding", bc_updates=3, critic_warmup=2)
    assert calls == [2, 2 + 20]             # the critic-only updates count; then 2 chunks of 10


@pytest.mark.parametrize("warmup", ["random", "scripted_sidewinding"])
def test_no_evaluation_of_the_warmup_actor(tmp_path, monkeypatch, warmup):
    """Periodic evaluations wait for the learner's actor: during the warm-up the actor has not
    been trained (random) or not acted (a teacher without cloning)."""
    calls = evaluations(tmp_path, monkeypatch, warmup=warmup, eval_every=10)
    assert calls == [10, 20]                # at 20 (after its 10 updates) and 30, not at 10


def test_the_target_entropy_can_keep_the_warm_starts_noise(tmp_path):
    """warmup_entropy: SAC's target entropy becomes the clone's entropy on the warm-up states
    (measured after cloning), and a checkpoint carries it to a resumed run."""
    from cobra_local_nav.learning.sac import SAC
    cfg = TrainConfig.from_dict({"total_steps": 30, "start_steps": 20, "chunk": 10, "eval_episodes": 1,
                                 "eval_every": 100_000, "checkpoint_every": 10, "warmup": "scripted_sidewinding",
                                 "warmup_noise": 0.05, "bc_updates": 50, "warmup_entropy": True,
                                 "sac": {"hidden": [8, 8], "batch_size": 8}})
    result = train(tmp_path / "run", SPEC, cfg, progress=False)
    sac = result["sac"]
    assert sac.target_entropy == result["counters"]["target_entropy"] != -6.0
    resumed = SAC(21, 6, cfg.sac)
    resumed.load_state_dict(sac.state_dict())
    assert resumed.target_entropy == pytest.approx(sac.target_entropy)
    with pytest.raises(ValueError, match="warmup_entropy"):
        TrainConfig.from_dict({"algo": "discrete_sac", "warmup_entropy": True})


def test_the_tilt_switch_warmup_and_its_switch_are_checked():
    cfg = TrainConfig.from_dict({"algo": "discrete_sac", "warmup": "tilt_switch", "bc_updates": 5, "bc_weight": 0.5,
                                 "switch": {"threshold_deg": 20.0}})
    assert cfg.switch == {"tilted": "wave_T5", "level": "residual_T6", "threshold_deg": 20.0, "smoothing": 0.5,
                          "source": "body", "hysteresis_deg": 0.0, "dwell_steps": 1, "consensus_deg": 0.0, "reach": 0,
                          "rough": None, "roughness_deg": 0.0, "roughness_smoothing": 0.9}
    rough = TrainConfig.from_dict({"algo": "discrete_sac", "warmup": "tilt_switch",
                                   "switch": {"rough": "sidewave_T3", "roughness_deg": 1.6}})
    assert rough.switch["rough"] == "sidewave_T3"                # a third gait, by name (checked by the worker)
    with pytest.raises(ValueError, match="roughness_deg"):
        TrainConfig.from_dict({"algo": "discrete_sac", "warmup": "tilt_switch", "switch": {"rough": "sidewave_T3"}})
    skin = TrainConfig.from_dict({"algo": "discrete_sac", "warmup": "tilt_switch", "switch": {"source": "skin"}})
    assert skin.switch["source"] == "skin"
    with pytest.raises(ValueError, match="source one of"):
        TrainConfig.from_dict({"algo": "discrete_sac", "warmup": "tilt_switch", "switch": {"source": "map"}})
    with pytest.raises(ValueError, match="switch takes the keys"):
        TrainConfig.from_dict({"algo": "discrete_sac", "switch": {"angle": 20.0}})
    with pytest.raises(ValueError, match="threshold_deg"):
        TrainConfig.from_dict({"algo": "discrete_sac", "warmup": "tilt_switch", "switch": {"threshold_deg": 0.0}})
    with pytest.raises(ValueError, match="hysteresis_deg"):
        TrainConfig.from_dict({"algo": "discrete_sac", "warmup": "tilt_switch", "switch": {"hysteresis_deg": 30.0}})
    with pytest.raises(ValueError, match="dwell_steps"):
        TrainConfig.from_dict({"algo": "discrete_sac", "warmup": "tilt_switch", "switch": {"dwell_steps": 0}})
    with pytest.raises(ValueError, match="reach"):               # a wider patch of skin: per joint only
        TrainConfig.from_dict({"algo": "discrete_sac", "warmup": "tilt_switch", "switch": {"reach": 1}})
    wide = TrainConfig.from_dict({"algo": "discrete_sac", "adaptors": "dec", "reach": 1})
    assert actor_spec(wide) == {"kind": "adaptors", "arch": "dec", "reach": 1}
    assert actor_spec(TrainConfig.from_dict({"algo": "discrete_sac"})) == {"kind": "adaptors", "arch": "dec"}
    for bad in ({"adaptors": "central", "reach": 1}, {"reach": -1}, {"reach": 1.5}):
        with pytest.raises(ValueError, match="reach"):
            TrainConfig.from_dict({"algo": "discrete_sac", **bad})
    with pytest.raises(ValueError, match="warmup must be one of"):
        TrainConfig.from_dict({"algo": "sac", "warmup": "tilt_switch"})


def test_a_kill_during_a_checkpoint_save_leaves_the_last_one_whole(tmp_path, monkeypatch):
    """Checkpoints are written to a .tmp folder and renamed: a save that dies half-way (here:
    the replay write raises, as a kill would end it) leaves ``latest`` on the previous one,
    which loads with its counters and replay; the next save clears the leftover."""
    import numpy as np

    from cobra_local_nav.learning.replay import ReplayBuffer
    from cobra_local_nav.learning.sac import SAC, SACConfig
    sac = SAC(4, 2, SACConfig(hidden=(8, 8), batch_size=4), seed=0)
    buf = ReplayBuffer(4, 2, capacity=16)
    buf.add_batch({"obs": np.ones((5, 4)), "act": np.zeros((5, 2)), "rew": np.arange(5.0),
                   "next_obs": np.ones((5, 4)), "done": np.zeros(5)})
    trainer.save_checkpoint(tmp_path, sac, buf, {"env_steps": 5, "updates": 1})

    def killed(*args, **kwargs):
        raise KeyboardInterrupt("killed while saving")
    monkeypatch.setattr(trainer.np, "savez", killed)
    with pytest.raises(KeyboardInterrupt):
        trainer.save_checkpoint(tmp_path, sac, buf, {"env_steps": 10, "updates": 2})
    assert (tmp_path / "checkpoints" / "step_000000010.tmp").is_dir()          # the half-written one
    loaded, counters = trainer.load_checkpoint(tmp_path, sac)
    assert counters == {"env_steps": 5, "updates": 1} and loaded.size == 5
    assert loaded.data["rew"][:5].tolist() == [0.0, 1.0, 2.0, 3.0, 4.0]
    monkeypatch.undo()
    trainer.save_checkpoint(tmp_path, sac, buf, {"env_steps": 10, "updates": 2})
    assert not (tmp_path / "checkpoints" / "step_000000010.tmp").exists()
    assert trainer.load_checkpoint(tmp_path, sac)[1]["env_steps"] == 10


def _state_equal(a: dict, b: dict) -> bool:
    """Nested state dicts (networks, optimizers) equal, tensors exactly."""
    import torch
    if isinstance(a, dict):
        return a.keys() == b.keys() and all(_state_equal(a[k], b[k]) for k in a)
    if isinstance(a, (list, tuple)):
        return len(a) == len(b) and all(_state_equal(x, y) for x, y in zip(a, b))
    if isinstance(a, torch.Tensor):
        return torch.equal(a, b)
    return a == b


def test_a_compact_checkpoint_restores_the_learner_with_a_bounded_replay_sample(tmp_path):
    """compact/: networks, optimizers, temperature and update counter as they were (a fresh
    learner made equal), the counters, and a replay sample within its MB budget."""
    import numpy as np
    from cobra_local_nav.learning.checkpoint import load_compact, save_compact
    from cobra_local_nav.learning.replay import ReplayBuffer
    from cobra_local_nav.learning.sac import SAC, SACConfig
    sac = SAC(4, 2, SACConfig(hidden=(8, 8), batch_size=8), seed=0)
    buf = ReplayBuffer(4, 2, capacity=5000, seed=0)
    n = 4000
    buf.add_batch({"obs": np.random.rand(n, 4), "act": np.random.rand(n, 2), "rew": np.arange(float(n)),
                   "next_obs": np.random.rand(n, 4), "done": np.zeros(n)})
    for _ in range(3):
        sac.update(buf.sample(8))
    run = tmp_path / "run"
    run.mkdir()
    (run / "progress.csv").write_text("env_steps\n100\n")
    folder = save_compact(run, sac, buf, {"env_steps": n, "episodes": 7}, max_mb=0.05)
    other = SAC(4, 2, SACConfig(hidden=(8, 8), batch_size=8), seed=1)
    assert not _state_equal(other.state_dict(), sac.state_dict())
    fresh = tmp_path / "fresh"
    fresh.mkdir()
    loaded, counters = load_compact(folder, other, fresh, capacity=5000)
    assert _state_equal(other.state_dict(), sac.state_dict()) and other.updates == 3
    assert counters == {"env_steps": n, "episodes": 7}
    per = 4 * (4 + 2 + 1 + 4 + 1)
    assert 0 < loaded.size <= 0.05 * 2**20 // per < n
    assert set(loaded.data["rew"][:loaded.size]) <= set(range(n))              # a sample of the replay
    assert (fresh / "progress.csv").read_text() == "env_steps\n100\n"          # the curve goes on
    with pytest.raises(FileNotFoundError, match="compact"):
        load_compact(tmp_path, other, fresh, capacity=10)


def test_a_run_resumed_from_its_compact_checkpoint_continues_counters_and_curve(tmp_path):
    """Lose the run folder but compact/: a new folder resumed from it carries on the env
    steps, the update counter and progress.csv."""
    import csv
    import shutil
    cfg = {"total_steps": 60, "start_steps": 20, "chunk": 10, "eval_episodes": 1, "eval_every": 100_000,
           "checkpoint_every": 30, "log_every": 10, "compact_mb": 0.01, "sac": {"hidden": [8, 8], "batch_size": 8}}
    first = tmp_path / "first"
    out = train(first, SPEC, TrainConfig.from_dict(cfg), progress=False)
    saved = tmp_path / "saved"
    shutil.copytree(first / "compact", saved)
    shutil.rmtree(first)
    second = tmp_path / "second"
    more = train(second, SPEC, TrainConfig.from_dict({**cfg, "total_steps": 90}), progress=False, resume_from=saved)
    assert more["counters"]["env_steps"] == 90 and more["sac"].updates == out["sac"].updates + 30
    assert (out["counters"]["sessions"], more["counters"]["sessions"]) == (1, 2)   # README's sessions
    again = train(tmp_path / "export", SPEC, TrainConfig.from_dict({**cfg, "total_steps": 90}), progress=False,
                  resume_from=second / "compact")                  # nothing left to train: an export
    assert again["counters"]["env_steps"] == 90 and again["counters"]["sessions"] == 2
    steps = [int(r["env_steps"]) for r in csv.DictReader(open(second / "progress.csv"))]
    assert steps == list(range(10, 100, 10))


@pytest.mark.parametrize("zero_mean_init", [True, False])
def test_the_gait_a_run_starts_from_is_the_curves_first_point(tmp_path, zero_mean_init):
    """A run that starts as a gait (a residual at its base, a shipped gait) logs that gait's
    selection return at step 0, before any update: the first point of its curve is what it
    has to beat. A run from scratch has no such row."""
    import csv
    cfg = TrainConfig.from_dict({"total_steps": 30, "start_steps": 20, "chunk": 10, "eval_episodes": 1,
                                 "eval_every": 100_000, "checkpoint_every": 100_000, "log_every": 10,
                                 "sac": {"hidden": [8, 8], "batch_size": 8, "zero_mean_init": zero_mean_init}})
    counters = train(tmp_path / "run", SPEC, cfg, progress=False)["counters"]
    rows = list(csv.DictReader(open(tmp_path / "run" / "progress.csv")))
    if not zero_mean_init:
        assert "start_eval_return" not in counters and [int(r["env_steps"]) for r in rows] == [10, 20, 30]
        return
    assert [int(r["env_steps"]) for r in rows] == [0, 10, 20, 30]
    assert int(rows[0]["updates"]) == 0
    assert float(rows[0]["eval_return"]) == pytest.approx(counters["start_eval_return"], abs=1e-4)


@pytest.mark.parametrize("weight", [0.0, 1.0])
def test_a_fine_tune_is_anchored_at_the_gait_it_starts_from(tmp_path, monkeypatch, weight):
    """With sac.prior_weight and a shipped gait as the warm-up (its actor the run's first one),
    the prior term is anchored at a frozen copy of that gait (SAC.set_prior); without the
    weight there is no anchor (the term is off)."""
    import numpy as np
    import torch
    from gymnasium import spaces

    from cobra_local_nav.learning import teachers
    from cobra_local_nav.learning.rollout import make_env
    from cobra_local_nav.networks import SquashedGaussianActor
    env = make_env(SPEC)
    obs_dim, act_dim = int(spaces.flatdim(env.observation_space)), int(np.prod(env.action_space.shape))
    env.close()
    torch.manual_seed(3)
    teacher = SquashedGaussianActor(obs_dim, act_dim, (8, 8))
    monkeypatch.setattr(trainer, "gait_teachers", lambda: ("teacher",))
    monkeypatch.setattr(trainer, "load_teacher", lambda name, env: teacher)
    monkeypatch.setattr(teachers, "load_teacher", lambda name, env: teacher)    # the warm-up's own import
    cfg = TrainConfig.from_dict({"total_steps": 30, "start_steps": 20, "chunk": 10, "eval_episodes": 1,
                                 "eval_every": 100_000, "checkpoint_every": 100_000, "warmup": "teacher",
                                 "sac": {"hidden": [8, 8], "batch_size": 8, "prior_weight": weight}})
    prior = train(tmp_path / "run", SPEC, cfg, progress=False)["sac"].prior
    if weight == 0.0:
        assert prior is None
        return
    assert prior is not teacher and not any(p.requires_grad for p in prior.parameters())
    assert all(torch.equal(a, b) for a, b in zip(prior.state_dict().values(), teacher.state_dict().values()))
