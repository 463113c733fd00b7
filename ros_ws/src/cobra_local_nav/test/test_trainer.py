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
