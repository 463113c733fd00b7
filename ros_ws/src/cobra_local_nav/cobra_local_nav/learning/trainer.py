"""The off-policy training loop: rollout workers -> central replay -> SAC learner (paper
Fig. 7), with checkpoints that a killed run resumes from.

- Workers (learning/cluster.py) run in this process (``workers=0``) or as Ray actors, on
  this machine or an existing cluster (``address``, ``resource``). Each
  is asked for ``chunk`` transitions at a time; the learner adds every chunk to its one replay
  buffer, does ``updates_per_step`` gradient steps per transition, and pushes the actor to all
  workers every ``sync_every`` updates with a version number (chunks report the version they
  were collected with: the staleness in the CSV).
- A Ray worker that dies is restarted by Ray and sent the weights again (cluster.py).
- Every ``checkpoint_every`` env steps the run folder gets a full checkpoint
  (``checkpoints/step_<n>/``) and a compact one (``compact/``, at most ``compact_mb`` MB of
  the replay: one to commit); learning/checkpoint.py says what each holds. ``resume`` picks
  the full ``latest`` up: the replay, the step and update counters and the CSV carry on.
  ``resume_from`` (a compact checkpoint, e.g. one committed from another machine) does the
  same into a new run folder with the replay's sample.
- Curves go to ``progress.csv`` and TensorBoard event files in ``tb/``.
"""

from __future__ import annotations

import csv
import json
import os
import time
from dataclasses import asdict, dataclass, field
from pathlib import Path

import numpy as np
import torch

from cobra_local_nav.learning.checkpoint import load_checkpoint, load_compact, save_checkpoint, save_compact  # noqa: F401
from cobra_local_nav.learning.replay import ReplayBuffer
from cobra_local_nav.learning.teachers import gait_teachers, load_teacher
from cobra_local_nav.learning.discrete_sac import DiscreteSAC, DiscreteSACConfig
from cobra_local_nav.learning.cluster import Workers
from cobra_local_nav.learning.oracle import TILT_SWITCH
from cobra_local_nav.learning.rollout import make_actor, make_env
from cobra_local_nav.learning.sac import SAC, SACConfig
from cobra_local_nav.networks import ADAPTOR_ARCHS, check_reach

CSV_FIELDS = ["env_steps", "updates", "wall_s", "episodes", "return_mean", "success_rate", "alpha",
              "critic_loss", "actor_loss", "entropy", "env_steps_per_s", "staleness", "eval_return"]


@dataclass
class TrainConfig:
    total_steps: int = 100_000
    start_steps: int = 2_000           # warm-up actions before the policy acts
    warmup: str = "random"             # "random" (uniform), "scripted_<gait>" (a teacher, + noise),
                                       # a shipped gait "M<i>" or "residual_T<i>" (learning.teachers.gait_teachers:
                                       # the actor starts as it too; a residual one needs the same base),
                                       # "auto" (scripts/train.py: the best scripted gait on the terrain),
                                       # "auto_library" (... the best shipped library gait: the next round),
                                       # or on CobraAdaptive-v0 "library" (the whole body on one gait at a time)
                                       # or "tilt_switch" (oracle.TiltSwitch, set by ``switch``: the cloned start),
                                       # or "base": a residual action of 0 plus noise (the base gait itself)
    warmup_noise: float = 0.1          # std of the noise on the teacher's actions (in [-1, 1] units);
                                       # "library": each joint's probability of a uniform gait instead
    warmup_hold: int = 10              # "library": env steps each whole-body gait is held
    switch: dict = field(default_factory=lambda: dict(TILT_SWITCH))   # warmup tilt_switch: oracle.TiltSwitch's
                                       # kwargs, its two gaits by name in the env's library
    bc_updates: int = 0                # behaviour-cloning steps of the actor on the warm-up data
    critic_warmup: int = 0             # critic-only updates after them (the actor held)
    bc_weight: float = 0.0             # weight of the cloning of the warm-up data in the actor loss
                                       # (sac.SAC.update, discrete_sac.DiscreteSAC.update), while the
                                       # replay keeps that data
    bc_filter: bool = True             # sac: clone only where the critics rate the teacher higher (Q-filter;
                                       # with noisy teacher actions it switches the cloning off: README)
    warmup_entropy: bool = False       # sac: after the warm start, SAC's target entropy is the clone's
                                       # entropy on the warm-up states (the teacher's noise), not -dim(A)
    updates_per_step: float = 1.0
    buffer_size: int = 300_000
    chunk: int = 50                    # transitions per worker call
    sync_every: int = 50               # updates between weight pushes
    checkpoint_every: int = 5_000      # env steps
    compact_mb: float = 4.0            # the compact checkpoint's replay sample (MB; <= 10 to commit)
    exploration: str = "white"         # sac's exploration noise along an episode: white, pink or red
                                       # (rollout.NOISE; colored_noise in sac.py)
    log_every: int = 1_000             # env steps
    eval_episodes: int = 5
    eval_every: int = 10_000           # env steps (and at the end); the best actor is kept
    algo: str = "sac"                  # "sac" (continuous) or "discrete_sac" (the Adaptors)
    adaptors: str = "dec"              # discrete_sac's actor: "dec" (decSAC), "central" (SAC) or "state"
                                       # (networks.StateHeads: the state alone, an ablation)
    reach: int = 0                     # decSAC: joint j reads links j - reach .. j + 1 + reach (0: its two)
    sac: SACConfig = field(default_factory=SACConfig)
    discrete: DiscreteSACConfig = field(default_factory=DiscreteSACConfig)

    @staticmethod
    def from_dict(d: dict) -> "TrainConfig":
        d = dict(d)
        sac = SACConfig(**{k: tuple(v) if k == "hidden" else v for k, v in d.pop("sac", {}).items()})
        discrete = DiscreteSACConfig(**d.pop("discrete", {}))
        switch = d.pop("switch", {})
        if not isinstance(switch, dict) or set(switch) - set(TILT_SWITCH):
            raise ValueError(f"training config: switch takes the keys {sorted(TILT_SWITCH)}, got {switch!r}")
        d["switch"] = {**TILT_SWITCH, **switch}
        unknown = set(d) - set(TrainConfig.__dataclass_fields__)
        if unknown:
            raise ValueError(f"training config: unknown keys {sorted(unknown)}")
        cfg = TrainConfig(sac=sac, discrete=discrete, **d)
        if cfg.algo not in ("sac", "discrete_sac") or cfg.adaptors not in ADAPTOR_ARCHS:
            raise ValueError(f"training config: algo must be sac or discrete_sac and adaptors one of {ADAPTOR_ARCHS}, "
                             f"got {cfg.algo!r}, {cfg.adaptors!r}")
        try:                                # the actor's own check, before any env is built
            check_reach(cfg.adaptors if cfg.algo == "discrete_sac" else cfg.algo, cfg.reach)
        except ValueError as e:
            raise ValueError(f"training config: {e}") from None
        from cobra_local_nav.gaits import gait_names
        allowed = (["random", "auto", "auto_library", "library", "base"] + [f"scripted_{g}" for g in gait_names()]
                   + list(gait_teachers()) if cfg.algo == "sac" else ["random", "library", "tilt_switch"])
        if cfg.warmup not in allowed:
            raise ValueError(f"training config: warmup must be one of {allowed} for {cfg.algo}, got {cfg.warmup!r}")
        if cfg.sac.bc_loss not in ("log_prob", "mse"):
            raise ValueError(f"training config: sac.bc_loss must be log_prob or mse, got {cfg.sac.bc_loss!r}")
        for key in ("smooth_weight", "prior_weight"):
            value = getattr(cfg.sac, key)
            if not (isinstance(value, (int, float)) and not isinstance(value, bool) and value >= 0):
                raise ValueError(f"training config: sac.{key} must be a number >= 0, got {value!r}")
        if cfg.algo == "discrete_sac" and cfg.warmup_entropy:
            raise ValueError("training config: warmup_entropy is for sac (discrete_sac's target entropy is "
                             "discrete.target_entropy_fraction)")
        if cfg.warmup == "tilt_switch":
            from cobra_local_nav.learning.oracle import TiltSwitch
            # every kwarg's range, TiltSwitch's own check (the gaits, by name: by the worker)
            TiltSwitch(0, 1, **{k: v for k, v in cfg.switch.items() if k not in ("tilted", "level", "rough")},
                       rough=2 if cfg.switch.get("rough") is not None else None)
        if cfg.exploration not in ("white", "pink", "red"):
            raise ValueError(f"training config: exploration must be white, pink or red, got {cfg.exploration!r}")
        if not 0.0 <= cfg.compact_mb <= 10.0:
            raise ValueError(f"training config: compact_mb must be in [0, 10] MB (it is committed), got {cfg.compact_mb!r}")
        if cfg.warmup_hold < 1 or not 0.0 <= cfg.warmup_noise <= (1.0 if cfg.algo == "discrete_sac" else 2.0):
            raise ValueError(f"training config: warmup_hold must be >= 1 and warmup_noise a probability "
                             f"(discrete_sac) or a std <= 2, got {cfg.warmup_hold!r}, {cfg.warmup_noise!r}")
        return cfg


def actor_spec(cfg: TrainConfig) -> dict:
    if cfg.algo == "sac":
        spec = {"kind": "gaussian", "hidden": list(cfg.sac.hidden)}
        return spec if cfg.exploration == "white" else {**spec, "noise": cfg.exploration}
    spec = {"kind": "adaptors", "arch": cfg.adaptors}
    return {**spec, "reach": cfg.reach} if cfg.reach else spec


def make_learner(cfg: TrainConfig, env, seed: int):
    """SAC, or DiscreteSAC with the Adaptors' actor and the centralized critic."""
    from gymnasium import spaces
    if cfg.algo == "sac":
        return SAC(int(spaces.flatdim(env.observation_space)), int(np.prod(env.action_space.shape)), cfg.sac, seed)
    from cobra_local_nav.learning.adaptors import JointActionCritic
    from cobra_local_nav.networks import CentralizedHeads
    torch.manual_seed(seed)
    history, n_tax = env.observation_space["tactile"].shape
    K, m = len(env.action_space.nvec), int(env.action_space.nvec[0])
    force = "tactile_force" in env.observation_space.spaces      # the critic reads what the actor can
    if cfg.discrete.critic == "joint":
        if force:
            raise ValueError("training config: discrete.critic joint does not read tactile_force; use the per-head critic")
        make_critic = lambda: JointActionCritic(history, n_tax, K, m)   # noqa: E731
    else:
        make_critic = lambda: CentralizedHeads(history, n_tax, K, m, force=force)   # noqa: E731
    return DiscreteSAC(make_actor(actor_spec(cfg), env), make_critic, K, m, cfg.discrete)


def actor_tensors(sac) -> dict:
    return {k: v.detach().clone() for k, v in sac.actor.state_dict().items()}


# ----------------------------------------------------------------- the loop
def train(run: Path, env_spec: dict, cfg: TrainConfig, seed: int = 0, workers: int = 0,
          address: str | None = None, resume: bool = False, progress: bool = True,
          resume_from: Path | None = None, resource: str | None = None) -> dict:
    run = Path(run)
    run.mkdir(parents=True, exist_ok=True)
    from gymnasium import spaces
    probe = make_env(env_spec)
    obs_dim = int(spaces.flatdim(probe.observation_space))
    act_dim = int(np.prod(probe.action_space.shape))
    sac = make_learner(cfg, probe, seed)
    if resume and resume_from is not None:
        raise ValueError("resume (this run's full checkpoint) or resume_from (a compact one), not both")
    teacher = cfg.warmup in gait_teachers()
    if teacher and not resume and resume_from is None:
        # The curriculum's next round, or a gait started from another terrain's: the actor
        # starts as the shipped gait it continues.
        sac.actor.load_state_dict(load_teacher(cfg.warmup, probe).state_dict())
        sac.reset_log_std()                   # its mean, and sac.init_log_std's spread (if set)
    if teacher and cfg.algo == "sac" and cfg.sac.prior_weight > 0:
        # Held near the gait it started from. A resumed run loads the anchor again by its name
        # (the anchor is not in the checkpoint): the shipped gait of that name at the time.
        sac.set_prior(load_teacher(cfg.warmup, probe))
    probe.close()
    batch_size = cfg.sac.batch_size if cfg.algo == "sac" else cfg.discrete.batch_size
    counters = {"env_steps": 0, "episodes": 0, "version": 0, "wall_s": 0.0, "sessions": 1}
    buf = ReplayBuffer(obs_dim, act_dim, cfg.buffer_size, seed)
    if resume:
        buf, counters = load_checkpoint(run, sac)
    elif resume_from is not None:
        buf, counters = load_compact(resume_from, sac, run, cfg.buffer_size)
    if (resume or resume_from is not None) and counters["env_steps"] < cfg.total_steps:
        counters["sessions"] = int(counters.get("sessions", 1)) + 1     # one more session of training
    (run / "config.json").write_text(json.dumps({"env": env_spec, "train": asdict(cfg), "seed": seed,
                                                 "workers": workers, "obs_dim": obs_dim, "act_dim": act_dim}, indent=2))
    # Workers' episode seeds derive from the run seed and the step count, so a resumed run does
    # not replay the episodes it already collected.
    pool = Workers(env_spec, actor_spec(cfg), seed + 1000 * (counters["env_steps"] + 1), workers, address,
                   cfg.warmup_noise, cfg.warmup_hold, resource, cfg.switch if cfg.warmup == "tilt_switch" else None)
    pool.push(actor_tensors(sac), counters["version"])
    from torch.utils.tensorboard import SummaryWriter
    tb = SummaryWriter(str(run / "tb"))
    new_csv = not (run / "progress.csv").exists() or not (resume or resume_from is not None)
    if not new_csv:        # rows logged after the checkpoint (a killed run) are collected again
        with open(run / "progress.csv", newline="") as f:
            kept = [r for r in csv.DictReader(f) if int(r["env_steps"]) <= counters["env_steps"]]
        with open(run / "progress.csv", "w", newline="") as f:
            out = csv.DictWriter(f, fieldnames=CSV_FIELDS)
            out.writeheader()
            out.writerows(kept)
    csv_file = open(run / "progress.csv", "w" if new_csv else "a", newline="")
    writer = csv.DictWriter(csv_file, fieldnames=CSV_FIELDS)
    if new_csv:
        writer.writeheader()
    bar = None
    if progress:
        from tqdm import tqdm
        bar = tqdm(total=cfg.total_steps, initial=counters["env_steps"], unit="step", dynamic_ncols=True)
    recent, stats, stale = [], {}, []
    t0, wall0 = time.monotonic(), counters["wall_s"]
    last_log = last_ckpt = last_eval = counters["env_steps"]
    since_sync, steps_at_log, time_at_log = 0, counters["env_steps"], time.monotonic()
    eval_seeds = [10_000 + i for i in range(cfg.eval_episodes)]
    eval_return = float("nan")

    def select(steps: int) -> float:
        """The actor's mean return on the selection episodes; the best actor so far is kept
        (seeds 10000+; the shipped policies are then judged on other seeds): what --ship installs."""
        pool.push(actor_tensors(sac), counters["version"])
        ret = float(np.mean(pool.selection_returns(eval_seeds)))
        counters["last_eval_return"] = ret
        if ret > counters.get("best_eval_return", -np.inf):
            counters["best_eval_return"], counters["best_step"] = ret, steps
            from safetensors.torch import save_file
            save_file(actor_tensors(sac), str(run / "best_actor.safetensors.tmp"))
            os.replace(run / "best_actor.safetensors.tmp", run / "best_actor.safetensors")
        return ret

    def log(steps: int) -> None:
        """One progress.csv row and its TensorBoard scalars: the counters, the last 20 training
        episodes, the learner's last stats and ``eval_return`` (NaN where no evaluation ran)."""
        nonlocal steps_at_log, time_at_log, stale
        now = time.monotonic()
        row = {"env_steps": steps, "updates": sac.updates, "wall_s": round(wall0 + now - t0, 1),
               "episodes": counters["episodes"],
               "return_mean": np.mean([e["return"] for e in recent]) if recent else float("nan"),
               "success_rate": np.mean([e["success"] for e in recent]) if recent else float("nan"),
               "alpha": stats.get("alpha", sac.alpha), "critic_loss": stats.get("critic_loss", float("nan")),
               "actor_loss": stats.get("actor_loss", float("nan")), "entropy": stats.get("entropy", float("nan")),
               "env_steps_per_s": (steps - steps_at_log) / max(now - time_at_log, 1e-9),
               "staleness": float(np.mean(stale)) if stale else 0.0, "eval_return": eval_return}
        writer.writerow({k: (round(v, 5) if isinstance(v, float) else v) for k, v in row.items()})
        csv_file.flush()
        for k, v in row.items():
            if k != "env_steps" and isinstance(v, (int, float)) and np.isfinite(v):
                tb.add_scalar(k, v, steps)
        tb.flush()
        if bar is not None:
            bar.set_postfix(sps=f"{row['env_steps_per_s']:.0f}", ret=f"{row['return_mean']:.2f}",
                            alpha=f"{row['alpha']:.3f}")
        steps_at_log, time_at_log, stale = steps, now, []

    try:
        starts_as_teacher = teacher or (cfg.algo == "sac" and cfg.sac.zero_mean_init)
        if starts_as_teacher and counters["env_steps"] == 0:
            # The gait it starts from (library gait, residual's base) is a candidate too, and
            # the curve's first point: what the run has to beat.
            eval_return = counters["start_eval_return"] = select(0)
            log(0)
            eval_return = float("nan")
        while counters["env_steps"] < cfg.total_steps:
            out = pool.next_chunk(cfg.chunk, cfg.warmup if counters["env_steps"] < cfg.start_steps else None)
            n = len(out["batch"]["rew"])
            buf.add_batch(out["batch"])
            counters["env_steps"] += n
            counters["episodes"] += len(out["episodes"])
            recent = (recent + out["episodes"])[-20:]
            if out["version"] >= 0:
                stale.append(counters["version"] - out["version"])
            if counters["env_steps"] >= cfg.start_steps and not counters.get("warm_started"):
                # The warm start, once, on the warm-up data: clone the teacher, then let
                # the critics learn its values before the actor follows them.
                for _ in range(0 if teacher else cfg.bc_updates):   # a copy needs no cloning
                    stats = {"bc_loss": sac.clone_update(buf.sample(batch_size))}
                for _ in range(cfg.critic_warmup):
                    stats = sac.update(buf.sample(batch_size), actor=False)
                if cfg.warmup_entropy:
                    with torch.no_grad():
                        _, logp = sac.actor(buf.sample(4096, first=cfg.start_steps)["obs"])
                    sac.target_entropy = counters["target_entropy"] = -float(logp.mean())
                counters["warm_started"] = True
                since_sync = cfg.sync_every
                if cfg.bc_updates and not teacher:
                    select(counters["env_steps"])     # the clone of the teacher is a candidate
            if buf.size >= batch_size and counters["env_steps"] >= cfg.start_steps:
                clone = cfg.bc_weight > 0 and cfg.warmup != "random" and not buf.wrapped
                for _ in range(int(round(n * cfg.updates_per_step))):
                    demo = buf.sample(batch_size, first=cfg.start_steps) if clone else None
                    batch = buf.sample(batch_size)
                    stats = (sac.update(batch, demo=demo, bc_weight=cfg.bc_weight) if cfg.algo != "sac" else
                             sac.update(batch, demo=demo, bc_weight=cfg.bc_weight, bc_filter=cfg.bc_filter))
                    since_sync += 1
                if since_sync >= cfg.sync_every:
                    counters["version"] += 1
                    pool.push(actor_tensors(sac), counters["version"])
                    since_sync = 0
            if bar is not None:
                bar.update(n)
            steps = counters["env_steps"]
            # Periodic evaluations start with the learner's actor (not the warm-up's actor).
            if (steps - last_eval >= cfg.eval_every and steps >= cfg.start_steps) or steps >= cfg.total_steps:
                last_eval = steps
                eval_return = select(steps)
            if steps - last_log >= cfg.log_every or steps >= cfg.total_steps:
                log(steps)
                last_log, eval_return = steps, float("nan")
            if steps - last_ckpt >= cfg.checkpoint_every or steps >= cfg.total_steps:
                last_ckpt = steps
                counters["wall_s"] = wall0 + time.monotonic() - t0
                save_checkpoint(run, sac, buf, counters)
                save_compact(run, sac, buf, counters, cfg.compact_mb)
    finally:
        if bar is not None:
            bar.close()
        csv_file.close()
        tb.close()
        pool.close()
        restarts = getattr(pool, "restarts", 0)
        if workers:                  # where each worker ran last (workers.json: README "Training on a cluster")
            (run / "workers.json").write_text(json.dumps({"address": address, "resource": resource,
                                                          "restarts": restarts, "workers": pool.placement()}, indent=2))
    return {"sac": sac, "counters": counters, "worker_restarts": restarts,
            "final_eval_return": counters.get("last_eval_return", float("nan")),
            "obs_dim": obs_dim, "act_dim": act_dim}
