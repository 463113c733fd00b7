"""What the skin tells about the ground (issue 18): can the taxels one Adaptor reads, those of
the two links beside its joint, tell which curriculum terrain lies under that joint?

The Adaptors can only choose a gait by touch where touch tells the patches apart. This probe
measures that before any Adaptor trains, as a classifier's held-out accuracy beside the
majority class's:
1. ``collect``: episodes in CobraAdaptive-v0, every policy step recording the flat
   observation, the terrain under each joint and under the centre of mass. ``drive`` picks
   the gaits: ``library``, the whole body on one gait of the library drawn uniformly and held
   for ``hold`` steps, whatever the ground (the probe then reads the ground, not which gait
   runs), or ``oracle``, the per-joint patch oracle (learning.oracle: each joint on the gait
   of the terrain under it, as a good Adaptor would drive it; the gait then tells the ground
   too). Either way each joint is switched to a uniform gait with probability ``noise``.
2. ``probe``: a small MLP per input, trained on one collection (training fields) and scored
   on another (held-out fields):
   - ``joint_skin``: a joint's own taxels (its two links', the Adaptor's input) summarized
     over the 1 s history per taxel (mean, std and max of log(1 + f), the fraction of frames
     in contact), with the joint's one-hot; target: the terrain under that joint;
   - ``whole_skin``: every joint's summary together (the centralized critic's skin);
     target: the terrain under the centre of mass;
   - ``state``: the 21-D robot state (joint angles, IMU, goal): the centralized SAC's extra
     input, for comparison; target: the terrain under the centre of mass.
   Each is scored on two targets: ``kind`` (which curriculum terrain) and ``descent``
   (whether it is a tilted one: T3, T5), overall and per phase-2 terrain.
A summary MLP gives a lower bound on what the input holds: a probe at the majority rate says
that these features do not tell, not that no network could.
"""

from __future__ import annotations

import numpy as np

STATE_DIM = 21


def _collect_job(job: tuple) -> dict:
    terrains, steps, terrain_seeds, seed, library, noise, episode_time, drive, hold = job
    import torch
    torch.set_num_threads(1)
    from cobra_local_nav.learning.oracle import PatchOracle, kind_at_com, kinds_at_joints
    from cobra_local_nav.learning.rollout import flatten_obs, make_env, swap_gaits
    env = make_env({"id": "CobraAdaptive-v0", "kwargs": {"library": list(library), "terrain": list(terrains),
                                                         "terrain_seeds": tuple(terrain_seeds),
                                                         "episode_time": episode_time}})
    base, gaits = env.unwrapped, env.get_wrapper_attr("library")
    oracle = PatchOracle(gaits, "joint")
    rng = np.random.default_rng(seed)
    rows = {"obs": [], "joint_kind": [], "com_kind": [], "terrain": [], "episode": [], "gait": []}
    last = None                                  # the gaits of the step before (what the history felt)
    obs, _ = env.reset(seed=int(rng.integers(2**31)))
    episode, held, gait = 0, 0, 0
    for _ in range(steps):
        kinds = kinds_at_joints(base)
        if drive == "oracle":
            action = np.array([oracle.gait_of(k) for k in kinds], np.int64)
        else:
            if held == 0:
                gait, held = int(rng.integers(len(gaits))), hold
            held -= 1
            action = np.full(len(kinds), gait, np.int64)
        action = swap_gaits(rng, action, len(gaits), noise)
        rows["obs"].append(flatten_obs(env.observation_space, obs))
        rows["joint_kind"].append(kinds)
        rows["com_kind"].append(kind_at_com(base))
        rows["terrain"].append(base.terrain)
        rows["episode"].append(episode)
        rows["gait"].append(action if last is None else last)
        last = action
        obs, _, terminated, truncated, _ = env.step(action)
        if terminated or truncated:
            obs, _ = env.reset(seed=int(rng.integers(2**31)))
            episode, held, last = episode + 1, 0, None
    env.close()
    return {"obs": np.asarray(rows["obs"], np.float32), "joint_kind": np.asarray(rows["joint_kind"]),
            "com_kind": np.asarray(rows["com_kind"]), "terrain": np.asarray(rows["terrain"]),
            "episode": np.asarray(rows["episode"]), "gait": np.asarray(rows["gait"], np.int64)}


DRIVES = ("library", "oracle")


def collect(terrains, steps: int, terrain_seeds, seed: int, library, noise: float = 0.1,
            episode_time: float = 30.0, workers: int = 1, drive: str = "library", hold: int = 10) -> dict:
    """``steps`` policy steps on ``terrains`` (fields drawn from the inclusive ``terrain_seeds``),
    split over ``workers`` processes (each its own seed); arrays: obs (N, D), joint_kind (N, K)
    and com_kind (N,) as terrain names, terrain (N,), episode (N,) (unique over workers), gait
    (N, K) (the library gait each joint ran over the step before, its own at an episode's start)."""
    if drive not in DRIVES or hold < 1:
        raise ValueError(f"touch probe: drive must be one of {DRIVES} and hold >= 1, got {drive!r}, {hold!r}")
    share = [steps // workers + (w < steps % workers) for w in range(workers)]
    jobs = [(tuple(terrains), n, tuple(terrain_seeds), [seed, w], tuple(library), noise, episode_time, drive, hold)
            for w, n in enumerate(share) if n]
    if workers == 1:
        parts = [_collect_job(j) for j in jobs]
    else:
        from cobra_bringup.evaluation.pool import spawn_pool
        with spawn_pool(workers) as pool:
            parts = pool.map(_collect_job, jobs)
    for w, part in enumerate(parts):
        part["episode"] = part["episode"] + w * steps            # episodes of different workers differ
    return {k: np.concatenate([p[k] for p in parts]) for k in parts[0]}


def joint_features(obs: np.ndarray, groups: np.ndarray, history: int, n_taxels: int) -> np.ndarray:
    """(N, K, 4 P): per joint, the summary over the history of each of its taxels (``groups``:
    networks.joint_taxels, -1 padding reads as a taxel never touched): mean, std and max of
    log(1 + f) and the fraction of frames in contact (f > 0.01 N)."""
    tax = np.log1p(np.clip(obs[:, STATE_DIM:STATE_DIM + history * n_taxels].reshape(-1, history, n_taxels), 0, None))
    tax = np.concatenate([tax, np.zeros_like(tax[..., :1])], -1)
    local = tax[:, :, np.where(groups < 0, n_taxels, groups)]        # (N, H, K, P)
    return np.concatenate([local.mean(1), local.std(1), local.max(1), (local > np.log1p(0.01)).mean(1)], -1)


def fit_probe(x_train, y_train, x_val, y_val, epochs: int = 15, seed: int = 0, hidden: int = 256) -> dict:
    """An MLP classifier (inputs standardized on the training set): its held-out accuracy and the
    majority class's (the training set's most frequent label, on the held-out set)."""
    import torch
    from torch import nn
    torch.manual_seed(seed)
    x_train, x_val = (torch.as_tensor(a, dtype=torch.float32) for a in (x_train, x_val))
    y_train, y_val = (torch.as_tensor(a, dtype=torch.int64) for a in (y_train, y_val))
    mu, sd = x_train.mean(0), x_train.std(0) + 1e-6
    x_train, x_val = (x_train - mu) / sd, (x_val - mu) / sd
    classes = int(max(y_train.max(), y_val.max())) + 1
    net = nn.Sequential(nn.Linear(x_train.shape[1], hidden), nn.ReLU(), nn.Linear(hidden, hidden), nn.ReLU(),
                        nn.Linear(hidden, classes))
    opt = torch.optim.Adam(net.parameters(), lr=1e-3)
    gen = torch.Generator().manual_seed(seed)
    for _ in range(epochs):
        perm = torch.randperm(len(x_train), generator=gen)
        for i in range(0, len(x_train), 1024):
            b = perm[i:i + 1024]
            loss = nn.functional.cross_entropy(net(x_train[b]), y_train[b])
            opt.zero_grad()
            loss.backward()
            opt.step()
    with torch.no_grad():
        pred = net(x_val).argmax(-1)
    majority = int(torch.bincount(y_train, minlength=classes).argmax())
    return {"pred": pred.numpy(), "accuracy": float((pred == y_val).float().mean()),
            "majority": float((y_val == majority).float().mean())}


def _scores(fit: dict, y_val: np.ndarray, terrain_val: np.ndarray, y_train: np.ndarray, terrain_train: np.ndarray) -> dict:
    """Overall and per phase-2 terrain: accuracy and the majority rate (within the terrain)."""
    out = {"accuracy": fit["accuracy"], "majority": fit["majority"], "n": int(len(y_val)), "per_terrain": {}}
    for t in sorted(set(terrain_val)):
        v, tr = terrain_val == t, terrain_train == t
        top = np.bincount(y_train[tr]).argmax() if tr.any() else -1
        out["per_terrain"][str(t)] = {"accuracy": float((fit["pred"][v] == y_val[v]).mean()),
                                      "majority": float((y_val[v] == top).mean()), "n": int(v.sum())}
    return out


def _gait_label(gait: np.ndarray, per_joint: bool) -> np.ndarray:
    """The gait that drove each joint over the step the history covers (per joint, flat), or
    the body's most common one."""
    if per_joint:
        return gait.ravel()
    return np.array([np.bincount(row).argmax() for row in gait])


def probe(train: dict, val: dict, groups: np.ndarray, history: int, n_taxels: int, epochs: int = 15,
          descent_kinds=("T3", "T5"), seed: int = 0) -> dict:
    """{input: {target: scores}} for the inputs joint_skin, whole_skin, state and the targets
    kind, descent (and gait, for the skins: module docstring)."""
    kinds = sorted(set(train["joint_kind"].ravel()) | set(val["joint_kind"].ravel())
                   | set(train["com_kind"]) | set(val["com_kind"]))
    code = {k: i for i, k in enumerate(kinds)}
    descent = np.array([k in descent_kinds for k in kinds])
    K = groups.shape[0]
    feats = {name: joint_features(d["obs"], groups, history, n_taxels) for name, d in (("train", train), ("val", val))}
    eye = np.eye(K, dtype=np.float32)

    def joint_x(f):
        return np.concatenate([f, np.broadcast_to(eye, (len(f), K, K))], -1).reshape(len(f) * K, -1)
    inputs = {
        "joint_skin": (joint_x(feats["train"]), joint_x(feats["val"]), "joint_kind"),
        "whole_skin": (feats["train"].reshape(len(feats["train"]), -1), feats["val"].reshape(len(feats["val"]), -1), "com_kind"),
        "state": (train["obs"][:, :STATE_DIM], val["obs"][:, :STATE_DIM], "com_kind")}
    out = {"kinds": kinds, "descent_kinds": list(descent_kinds), "steps": {"train": len(train["obs"]), "val": len(val["obs"])}}
    for name, (x_train, x_val, label) in inputs.items():
        y_train = np.vectorize(code.get)(train[label]).ravel()
        y_val = np.vectorize(code.get)(val[label]).ravel()
        t_train = np.repeat(train["terrain"], K) if label == "joint_kind" else train["terrain"]
        t_val = np.repeat(val["terrain"], K) if label == "joint_kind" else val["terrain"]
        out[name] = {}
        targets = {"kind": (y_train, y_val), "descent": (descent[y_train].astype(int), descent[y_val].astype(int))}
        if name != "state":                      # the positive control: which gait the skin felt
            targets["gait"] = tuple(_gait_label(d["gait"], per_joint=label == "joint_kind") for d in (train, val))
        for target, (yt, yv) in targets.items():
            out[name][target] = _scores(fit_probe(x_train, yt, x_val, yv, epochs, seed), yv, t_val, yt, t_train)
    straddle = [(len(set(row)) > 1) for row in val["joint_kind"]]
    out["body_on_two_kinds"] = float(np.mean(straddle))        # steps with the body over 2+ terrains
    return out


def probe_table(result: dict) -> str:
    """Markdown: per input and target, held-out accuracy against the majority rate, overall and per terrain."""
    terrains = sorted(result["joint_skin"]["kind"]["per_terrain"])
    lines = ["| input | target | all | " + " | ".join(terrains) + " |", "|---" * (3 + len(terrains)) + "|"]
    for name in ("joint_skin", "whole_skin", "state"):
        for target in [t for t in ("kind", "descent", "gait") if t in result[name]]:
            s = result[name][target]
            cells = [f"{c['accuracy']:.2f}" + (f" ({c['majority']:.2f})" if c["majority"] < 1.0 else "")
                     for c in (s["per_terrain"][t] for t in terrains)]
            lines.append(f"| {name} | {target} | {s['accuracy']:.2f} ({s['majority']:.2f}) | " + " | ".join(cells) + " |")
    lines.append(f"\nheld-out accuracy; in brackets the majority class's (overall: the training set's most "
                 f"frequent label; per terrain: that terrain's, left out where it has one label only, where the "
                 f"accuracy is the recall of its label); body over two terrains or more on "
                 f"{100 * result['body_on_two_kinds']:.0f} % of the held-out steps")
    return "\n".join(lines)


def run(terrains, library, steps: int, val_steps: int, train_seeds, val_seeds, epochs: int = 15,
        noise: float = 0.1, workers: int = 1, seed: int = 0, drive: str = "library") -> dict:
    """Collect on the training fields and on the held-out fields, then probe (the whole measure)."""
    from cobra_local_nav.learning.rollout import make_env
    from cobra_local_nav.networks import joint_taxels
    env = make_env({"id": "CobraAdaptive-v0", "kwargs": {"library": list(library), "terrain": terrains[0]}})
    history, n_taxels = env.observation_space["tactile"].shape
    groups = joint_taxels(env.unwrapped.sim.layout.link, env.unwrapped.sim.n_joints)
    env.close()
    train = collect(terrains, steps, train_seeds, seed, library, noise, workers=workers, drive=drive)
    val = collect(terrains, val_steps, val_seeds, seed + 1, library, noise, workers=workers, drive=drive)
    out = probe(train, val, groups, history, n_taxels, epochs, seed=seed)
    out.update({"terrains": list(terrains), "library": list(library), "noise": noise, "drive": drive, "epochs": epochs,
                "train_seeds": list(train_seeds), "val_seeds": list(val_seeds), "seed": seed})
    return out
