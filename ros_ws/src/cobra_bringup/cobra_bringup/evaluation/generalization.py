"""Returns of the shipped policies on the terrains (paper Table 1), the Adaptors' gait mixing
(the softmax ablation) and their touch ablation: one cell (method x terrain) per job, run in a
worker process."""

from __future__ import annotations

EPISODE = {"episode_time": 30.0}


def load_worker(method: str, terrain: str):
    """A rollout worker with the shipped policy ``method`` in its training env on ``terrain``,
    and the env's kwargs (learning.rollout.shipped_worker, 30 s episodes)."""
    from cobra_local_nav.learning.rollout import shipped_worker
    return shipped_worker(method, terrain, EPISODE["episode_time"])


def shipped_wave(method: str):
    """(base gait, x) of a shipped steered wave (a CMA-ES wave with no network:
    library.steered_wave), run as its search ran it; None for any other policy."""
    from cobra_local_nav.library import GaitActor, policies_dir
    from cobra_local_nav.policy_files import load_policy
    _, manifest = load_policy(policies_dir() / method)
    if manifest.get("env", {}).get("kwargs", {}).get("action") != "steered_wave":
        return None
    gait = GaitActor(policies_dir() / method)
    return gait.residual.gait_name, gait.wave


def deterministic(worker):
    """The worker's actor as a run_episodes policy (learning.rollout.deterministic)."""
    from cobra_local_nav.learning import rollout
    return rollout.deterministic(worker)


def cell(job: tuple) -> tuple:
    """(method, terrain, returns) of one method on one terrain; ``seeds`` are reset seeds (on
    heightfield 0) or (terrain seed, reset seed) pairs (learning.episodes.episode_pairs). A
    fourth element, the path of a wave search's result.json, makes the method that wave."""
    method, terrain, seeds, *wave = job
    import torch
    torch.set_num_threads(1)
    from cobra_local_nav.learning.episodes import run_episodes, SteeredGait
    from cobra_local_nav.learning.rollout import make_env
    shipped = None if method.startswith("scripted_") or (wave and wave[0]) else shipped_wave(method)
    if method.startswith("scripted_") or (wave and wave[0]) or shipped:
        from cobra_local_nav.learning.wave_search import load_wave, wave_policy
        env = make_env({"id": "CobraCPG-v0", "kwargs": {"tactile": False, "terrain": terrain, **EPISODE}})
        if shipped or (wave and wave[0]):
            policy = wave_policy(*(shipped or load_wave(wave[0])))
        else:
            policy = SteeredGait(method.removeprefix("scripted_"))
        eps = run_episodes(env, policy, seeds)
        return method, terrain, [e["return"] for e in eps]
    worker, kwargs = load_worker(method, terrain)
    eps = run_episodes(worker.env, deterministic(worker), seeds)
    # r1 is paid every step: an env with shorter steps (RJ: 0.1 s) sums it more often. Its
    # return is put on the 0.5 s step of the others: r1 x (step / 0.5 s) + r2.
    scale = float(kwargs.get("policy_dt", 0.5)) / 0.5
    return method, terrain, [e["r1"] * scale + e["r2"] for e in eps]


def mixing_cell(job: tuple) -> tuple:
    """(method, terrain, stats) of the Adaptors' gait weights: per step and joint, the
    entropy of the weights over the m gaits (in units of log m: 0 is one gait, 1 the average
    gait) and the largest weight, with the mean return and each episode's (``returns``, in the
    order of ``seeds``: paired with every other cell on the same episodes)."""
    method, terrain, seeds, *_ = job
    import numpy as np
    import torch
    torch.set_num_threads(1)
    from cobra_local_nav.learning.episodes import run_episodes
    worker, _ = load_worker(method, terrain)
    act, weights_of = deterministic(worker), worker.env.get_wrapper_attr("weights")
    weights = []

    def recorded(env, obs):
        a = act(env, obs)
        weights.append(weights_of(a))                           # (m, n) for this step
        return a
    eps = run_episodes(worker.env, recorded, seeds)
    w = np.stack(weights)                                       # (steps, m, n)
    entropy = -(w * np.log(np.clip(w, 1e-12, 1.0))).sum(1) / np.log(w.shape[1])
    return method, terrain, {"entropy_over_log_m": float(entropy.mean()), "max_weight": float(w.max(1).mean()),
                             "return": float(np.mean([e["return"] for e in eps])), "n": len(seeds),
                             "returns": [float(e["return"]) for e in eps]}


TOUCH_KEYS = ("tactile", "tactile_force")    # what the skin says: the taxels, and the links' forces from them


def touch_cell(job: tuple) -> tuple:
    """(method, terrain, {"as_is", "mean_touch"}: returns) of the Adaptors on the same episodes
    twice: as they are, and with the taxel history replaced by its mean over the first run's
    steps (the level of touch kept, what it says moment to moment removed: issue 18's "touch is
    used"); the links' contact forces (``tactile_force``), computed from the taxels, likewise."""
    method, terrain, seeds, *_ = job
    import numpy as np
    import torch
    torch.set_num_threads(1)
    from cobra_local_nav.learning.episodes import run_episodes
    worker, _ = load_worker(method, terrain)
    act = deterministic(worker)
    keys = [k for k in TOUCH_KEYS if k in worker.env.observation_space.spaces]
    seen = {k: [] for k in keys}

    def as_is(env, obs):
        for k in keys:
            seen[k].append(obs[k].mean(0))
        return act(env, obs)
    normal = [e["return"] for e in run_episodes(worker.env, as_is, seeds)]
    mean = {k: np.mean(seen[k], 0).astype(np.float32) for k in keys}

    def mean_touch(env, obs):
        return act(env, {**obs, **{k: np.broadcast_to(mean[k], obs[k].shape).copy() for k in keys}})
    ablated = [e["return"] for e in run_episodes(worker.env, mean_touch, seeds)]
    return method, terrain, {"as_is": normal, "mean_touch": ablated}


def touch_table(results: dict, methods, terrains) -> str:
    """Per method and terrain: the return as is and with mean touch, and what touch is worth
    (the paired difference, its z, and the share of the return it costs to lose it)."""
    import numpy as np
    from cobra_local_nav.learning.episodes import paired
    lines = ["| method | terrain | as is | mean touch | as is - mean touch | z | cost of losing touch |",
             "|---|---|---|---|---|---|---|"]
    for m in methods:
        for t in terrains:
            cell = results.get(m, {}).get(t)
            if cell is None:
                continue
            a, b = np.asarray(cell["as_is"], float), np.asarray(cell["mean_touch"], float)
            d = paired(a, b)
            cost = 1.0 - b.mean() / a.mean() if a.mean() else float("nan")
            lines.append(f"| {m} | {t} | {a.mean():.1f} | {b.mean():.1f} | {d['diff']:+.1f} ± {d['sem']:.1f} | "
                         f"{d['z']:.1f} | {100 * cost:.0f} % |")
    return "\n".join(lines)


def table(results: dict, methods, terrains) -> str:
    lines = ["| method | " + " | ".join(terrains) + " |", "|---" * (len(terrains) + 1) + "|"]
    for m in methods:
        row = []
        for t in terrains:
            c = results.get(m, {}).get(t)
            row.append("missing" if c is None else f"{c['mean']:.1f} ± {c.get('sem', c['std']):.1f}")
        lines.append(f"| {m} | " + " | ".join(row) + " |")
    return "\n".join(lines)


def paired_table(results: dict, methods, terrains, against: str) -> str:
    """Each method's paired difference from ``against`` on the same episodes: diff ± its
    standard error, bold where |diff| >= 2 standard errors."""
    from cobra_local_nav.learning.episodes import paired
    lines = [f"| method - {against} | " + " | ".join(terrains) + " |", "|---" * (len(terrains) + 1) + "|"]
    for m in methods:
        if m == against:
            continue
        row = []
        for t in terrains:
            a, b = results.get(m, {}).get(t), results.get(against, {}).get(t)
            if a is None or b is None or "returns" not in a or "returns" not in b:
                row.append("missing")
                continue
            d = paired(a["returns"], b["returns"])
            text = f"{d['diff']:+.1f} ± {d['sem']:.1f}"
            row.append(f"**{text}**" if abs(d["z"]) >= 2 else text)
        lines.append(f"| {m} | " + " | ".join(row) + " |")
    return "\n".join(lines)


def mixing_table(results: dict, methods, terrains) -> str:
    """Per method: the weights' entropy (log m units) and largest weight, over the terrains."""
    lines = ["| method | weight entropy / log m | largest weight | return |", "|---|---|---|---|"]
    for m in methods:
        cells = [results[m][t] for t in terrains if t in results.get(m, {})]
        if not cells:
            lines.append(f"| {m} | missing | missing | missing |")
            continue
        mean = {k: sum(c[k] for c in cells) / len(cells) for k in ("entropy_over_log_m", "max_weight", "return")}
        lines.append(f"| {m} | {mean['entropy_over_log_m']:.3f} | {mean['max_weight']:.3f} | {mean['return']:.1f} |")
    return "\n".join(lines)


def winners_table(results: dict, methods, terrains) -> str:
    """Per terrain: the best method, the runner-up and the winner's paired lead over it (± its
    standard error; 'leads' at 2 standard errors or more)."""
    from cobra_local_nav.learning.episodes import paired
    lines = ["| terrain | best | runner-up | lead | z | leads |", "|---|---|---|---|---|---|"]
    for t in terrains:
        cells = sorted(((results[m][t]["mean"], m) for m in methods if t in results.get(m, {})), reverse=True)
        if len(cells) < 2:
            lines.append(f"| {t} | missing | | | | |")
            continue
        (ma, a), (mb, b) = cells[0], cells[1]
        d = paired(results[a][t]["returns"], results[b][t]["returns"])
        lines.append(f"| {t} | {a} ({ma:.1f}) | {b} ({mb:.1f}) | {d['diff']:+.1f} ± {d['sem']:.1f} | "
                     f"{d['z']:.1f} | {'yes' if d['z'] >= 2 else 'no'} |")
    return "\n".join(lines)
