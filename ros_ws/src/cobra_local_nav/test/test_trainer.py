"""The training loop's selection: which actors are evaluated as candidates for shipping."""

import pytest

from cobra_local_nav.learning import trainer
from cobra_local_nav.learning.trainer import TrainConfig, train

SPEC = {"id": "CobraCPG-v0", "kwargs": {"tactile": False, "action": "wave", "terrain": "T1", "episode_time": 2.0}}


def evaluations(tmp_path, monkeypatch, **cfg) -> list[int]:
    """The learner's update count at each selection evaluation of a tiny run."""
    calls, real = [], trainer.Workers.evaluate
    sacs = []
    real_make = trainer.make_learner

    def make(*a, **k):
        sacs.append(real_make(*a, **k))
        return sacs[-1]

    def record(self, seeds):
        calls.append(sacs[0].updates)
        return real(self, seeds)
    monkeypatch.setattr(trainer, "make_learner", make)
    monkeypatch.setattr(trainer.Workers, "evaluate", record)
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
