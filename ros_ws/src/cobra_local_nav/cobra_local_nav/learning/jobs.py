"""One training job from its config to its shipped folder, behind scripts/train.py (which only
parses the arguments): the config and env spec, the base and teacher picked by measurement
(``auto``), the held-out test episodes of the trained actor beside the gaits it should beat,
its manifest and curves, and the copy into the shipped policies folder."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import numpy as np

SELECTION_SEEDS = 10_000                     # the trainer's selection episodes start here


def load_job_config(path: Path):
    """(raw YAML, TrainConfig) of a training YAML; ValueError (and the YAML/OS errors) say why not."""
    from cobra_common.yaml_config import load, record
    from cobra_local_nav.learning.trainer import TrainConfig
    raw = load(path, record({"env": record({"id": {"type": "string"}}, {"kwargs": {"type": "object"}}),
                             "train": {"type": "object"}}))
    return raw, TrainConfig.from_dict(raw["train"])


def env_spec_of(raw: dict, terrain: str | None = None, terrain_seed: int | None = None) -> dict:
    """The run's env spec: the config's env, on one heightfield (``terrain_seed``) or a fresh
    one per episode from worlds.yaml's training range, on ``terrain`` if given."""
    from cobra_sim.worlds import seed_range
    fields = ({"terrain_seed": terrain_seed} if terrain_seed is not None
              else {"terrain_seeds": list(seed_range("terrain_train"))})
    spec = {"id": raw["env"]["id"], "kwargs": {**raw["env"].get("kwargs", {}), **fields}}
    if terrain:
        spec["kwargs"]["terrain"] = terrain
    return spec


def terrains_of(env_spec: dict) -> list[str]:
    t = env_spec["kwargs"].get("terrain", "T1")
    return [t] if isinstance(t, str) else list(t)


RESIDUAL_KEYS = ("base_gait", "residual_scale", "yaw_offset", "base_offset")


def plain_cpg_env(env_spec: dict):
    """CobraCPG-v0 on the same terrains and episodes as ``env_spec``, with the 43 CPG inputs as
    action: where the scripted gaits run (a residual env's action is a correction, not a gait)."""
    from cobra_local_nav.learning.rollout import make_env
    kwargs = {k: v for k, v in env_spec["kwargs"].items() if k not in RESIDUAL_KEYS}
    return make_env({"id": "CobraCPG-v0", "kwargs": {**kwargs, "action": "full"}})


def best_scripted(env_spec: dict, episodes: int) -> tuple[str, dict]:
    """The scripted gait that scores best on the training env's selection episodes (seeds
    10000+, the trainer's), and every gait's mean return there."""
    from cobra_local_nav.gaits import gait_names
    from cobra_local_nav.learning.episodes import run_episodes, SteeredGait
    env = plain_cpg_env(env_spec)
    seeds = [SELECTION_SEEDS + i for i in range(episodes)]
    returns = {f"scripted_{g}": float(np.mean([e["return"] for e in run_episodes(env, SteeredGait(g), seeds)]))
               for g in gait_names()}
    env.close()
    return max(returns, key=returns.get), returns


def pick_teacher(env_spec: dict, warmup: str, episodes: int) -> tuple[str, dict]:
    """The teacher of the warm start, i.e. the curriculum, and every candidate's return. Round 1
    (``auto``): the scripted gait that scores best on this terrain. A next round
    (``auto_library``): the shipped library gait that scores best here (copied, and a selection
    candidate itself, so the round never ships worse than it started on the selection
    episodes). Measured on the selection episodes that the trained Mi is chosen on. A library
    gait that is missing, corrupt or mismatched raises PolicyFileError (a ValueError)."""
    from cobra_local_nav.gaits import gait_names
    from cobra_local_nav.learning.episodes import actor_policy, run_episodes, SteeredGait
    from cobra_local_nav.learning.rollout import make_env
    from cobra_local_nav.library import LIBRARY
    from cobra_local_nav.learning.teachers import load_teacher
    env = make_env(env_spec)
    try:
        candidates = {f"scripted_{g}": SteeredGait(g) for g in gait_names()}
        if warmup == "auto_library":
            candidates = {m: actor_policy(load_teacher(m, env)) for m in LIBRARY}
        seeds = [SELECTION_SEEDS + i for i in range(episodes)]
        returns = {c: float(np.mean([e["return"] for e in run_episodes(env, policy, seeds)]))
                   for c, policy in candidates.items()}
    finally:
        env.close()
    return max(returns, key=returns.get), returns


TEST_SEEDS = [20_000 + i for i in range(10)]    # held out: not the selection episodes (10000+)


def judge(env_spec: dict, actor_spec: dict, actor, teacher: str | None = None) -> dict:
    """Mean return (and success rate) of the shipped actor on the held-out test episodes
    (TEST_SEEDS), beside each scripted gait's where the env takes CPG inputs and the library
    gait it started from (``teacher``): the numbers that say whether a policy beats them."""
    from cobra_local_nav.gaits import gait_names
    from cobra_local_nav.learning.episodes import run_episodes, SteeredGait
    from cobra_local_nav.learning.rollout import RolloutWorker, flatten_obs
    worker = RolloutWorker(env_spec, actor_spec, seed=0)
    worker.set_weights(actor.state_dict(), 0)
    env, space = worker.env, worker.env.observation_space

    def learned(e, obs):
        return worker.env_action(worker.policy_action(flatten_obs(space, obs), deterministic=True))
    policies = {"policy": learned}
    scripted_env = None
    if env_spec["id"] == "CobraCPG-v0":
        policies.update({f"scripted_{g}": SteeredGait(g) for g in gait_names()})
        scripted_env = plain_cpg_env(env_spec)
    if teacher is not None:
        from cobra_local_nav.learning.episodes import actor_policy
        from cobra_local_nav.learning.teachers import load_teacher
        policies[teacher] = actor_policy(load_teacher(teacher, env))
    out = {}
    for name, pol in policies.items():
        eps = run_episodes(scripted_env if name.startswith("scripted_") else env, pol, TEST_SEEDS)
        out[name] = {"return": round(float(np.mean([e["return"] for e in eps])), 3),
                     "success": round(float(np.mean([e["success"] for e in eps])), 3)}
    env.close()
    if scripted_env is not None:
        scripted_env.close()
    return {"seeds": [TEST_SEEDS[0], TEST_SEEDS[-1]], **out}


def plot_curves(run: Path, out_png: Path, title: str, eval_episodes: int) -> None:
    import csv
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    rows = list(csv.DictReader(open(run / "progress.csv")))
    steps = [int(r["env_steps"]) for r in rows]
    fig, ax = plt.subplots(figsize=(6, 3.5))
    ax.plot(steps, [float(r["return_mean"]) for r in rows], label="training episodes (last 20)")
    ev = [(s, float(r["eval_return"])) for s, r in zip(steps, rows) if r["eval_return"] not in ("", "nan")]
    if ev:
        ax.plot(*zip(*ev), "o-", label=f"evaluation (deterministic, {eval_episodes} fixed goals)")
    ax.set_xlabel("env steps (0.5 s each)")
    ax.set_ylabel("episode return (r1 + r2)")
    ax.set_title(title)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out_png, dpi=100)
    plt.close(fig)


def export_policy(run: Path, result: dict, cfg, env_spec: dict, name: str, kind: str, seed: int, workers: int,
                  teacher_returns: dict) -> dict:
    """The run's policy/ folder (its best actor, weights + manifest, with the held-out test
    returns beside the gaits it should beat) and curves.png; returns the manifest."""
    from cobra_local_nav.learning.trainer import actor_spec
    from cobra_local_nav.learning.teachers import gait_teachers
    from cobra_local_nav.policy_files import save_policy
    sac, counters = result["sac"], result["counters"]
    actor = sac.actor
    if (run / "best_actor.safetensors").is_file():
        from safetensors.torch import load_file
        actor.load_state_dict(load_file(str(run / "best_actor.safetensors")))
    terrains = terrains_of(env_spec)
    test = judge(env_spec, actor_spec(cfg), actor, cfg.warmup if cfg.warmup in gait_teachers() else None)
    manifest = {"name": name, "kind": kind, "terrains": terrains, "steps": counters["env_steps"],
                "seed": seed, "final_eval_return": result["final_eval_return"],
                "best_eval_return": counters.get("best_eval_return"), "selected_step": counters.get("best_step"),
                "start_eval_return": counters.get("start_eval_return"),
                "obs_dim": result["obs_dim"], "act_dim": result["act_dim"], "hidden": list(cfg.sac.hidden),
                "actor": actor_spec(cfg),
                "env": env_spec, "wall_s": round(counters["wall_s"], 1), "sessions": counters.get("sessions", 1),
                "workers": workers,
                "worker_restarts": result["worker_restarts"], "teacher": cfg.warmup,
                "teacher_returns": teacher_returns, "test": test}
    if kind == "adaptors":                          # the gaits its one-hot choices index
        from cobra_local_nav.library import LIBRARY, library_sha256, load_library
        kw = env_spec["kwargs"]
        lib = load_library(tuple(kw.get("library", LIBRARY)), kw.get("library_dir"))
        manifest["library_sha256"] = library_sha256(lib)
    save_policy(run / "policy", actor.state_dict(), manifest)
    plot_curves(run, run / "curves.png", f"{name} on {'+'.join(terrains)}", cfg.eval_episodes)
    return manifest


def ship(run: Path, dest: Path) -> None:
    """Copy a run's policy/ and its curve, progress log and config into the shipped folder ``dest``."""
    shutil.rmtree(dest, ignore_errors=True)
    shutil.copytree(run / "policy", dest)
    for f in ("progress.csv", "curves.png", "config.yaml"):
        shutil.copy(run / f, dest / f)


def summary(manifest: dict) -> str:
    return json.dumps({k: manifest[k] for k in ("name", "steps", "best_eval_return", "selected_step", "test",
                                                "wall_s")})
