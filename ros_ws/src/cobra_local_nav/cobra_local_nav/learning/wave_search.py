"""A per-terrain wave found by CMA-ES: the steered scripted gait's 6 wave parameters and a
yaw-only offset, searched for the best return on a terrain's training fields.

Hansen, "The CMA Evolution Strategy: A Tutorial" (arXiv:1604.00772), through the ``cma``
package. The search is over x in [-1, 1]^7, the same units as the residual action
(cobra_local_nav.residual): the wave is ``ResidualWave(base_gait, scale=1).inputs(base, x)``,
so x = 0 is the preset itself and x spans each wave field's whole range. Each candidate runs
the steered wave on ``episodes`` episodes of the training fields; every generation draws new
episodes (seeds from the generation number), the same for all its candidates (common random
numbers: candidates are ranked on the same episodes). The result is a wave for a gaits.yaml
entry or a residual run's base, and the search's log (one row per generation).

With ``over`` (a shipped residual gait), the search is over that gait's ``base_offset`` with
its trained actor on top: x is the fixed correction under the learned one (residual.ResidualWave's
offset), x0 defaults to the gait's own offset, and "preset" is the gait as shipped. It asks
whether a terrain wants a wave of its own under a gait that was trained elsewhere.
"""

from __future__ import annotations

import copy
import csv
import json
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np

from cobra_local_nav.residual import RESIDUAL_DIM


@dataclass(frozen=True)
class SearchConfig:
    terrain: str = "T1"
    base_gait: str = "sidewinding"
    generations: int = 20
    popsize: int = 10
    episodes: int = 8                      # per candidate and generation
    sigma0: float = 0.1                    # first step size, in [-1, 1] units (0.3 broke rolling and tumbling)
    episode_time: float = 30.0
    seed: int = 0
    stds: tuple | None = None              # per field (the 6 wave fields, the yaw offset), a factor on
                                           # sigma0 (cma's CMA_stds): small where a scan found a sharp field
    x0: tuple | None = None                # where the search starts (None: the preset, x = 0); a previous
                                           # search's mean carries that search on (with a new seed)
    over: str | None = None                # a shipped residual gait: search its base_offset under its actor

    def check(self) -> "SearchConfig":
        if not (self.generations >= 1 and self.popsize >= 2 and self.episodes >= 1 and 0 < self.sigma0 <= 1):
            raise ValueError(f"wave search: generations >= 1, popsize >= 2, episodes >= 1, 0 < sigma0 <= 1; got {self}")
        if self.stds is not None and not (len(self.stds) == RESIDUAL_DIM and all(0 < v <= 10 for v in self.stds)):
            raise ValueError(f"wave search: stds must be {RESIDUAL_DIM} factors in (0, 10], got {self.stds!r}")
        if self.x0 is not None and not (len(self.x0) == RESIDUAL_DIM and all(abs(v) <= 1 for v in self.x0)):
            raise ValueError(f"wave search: x0 must be {RESIDUAL_DIM} numbers in [-1, 1], got {self.x0!r}")
        return self


YAW_OFFSET = 0.1                           # rad at x[6] = 1, as the residual's (BRIEF's delta bound)


def wave_policy(base_gait: str, x):
    """The steered ``base_gait`` with the wave correction ``x`` as a run_episodes policy on
    CobraCPG-v0's 43 CPG inputs (x = 0: the scripted gait itself)."""
    from cobra_local_nav.residual import ResidualWave
    wave, x = ResidualWave(base_gait, scale=1.0, yaw_offset=YAW_OFFSET), np.asarray(x, float)

    class Policy:
        def reset(self):
            wave.reset()

        def __call__(self, env, obs):
            base = env.unwrapped
            sx, sy, _, yaw = base.sim.robot_frame()
            return np.concatenate(wave.step(sx, sy, yaw, *base.goal_pos[:2], x)).astype(np.float32)
    return Policy()


def load_wave(path) -> tuple[str, np.ndarray]:
    """(base gait, x) of a search's result.json (the distribution's mean, not its luckiest draw),
    or of a wave policy folder that export_wave wrote (a shipped wave: its x)."""
    if Path(path).is_dir():
        from cobra_local_nav.policy_files import PolicyFileError, load_policy
        try:
            tensors, manifest = load_policy(Path(path), {"kind": "gait"})
            if manifest["actor"]["kind"] != "steered_wave":
                raise ValueError(f"a {manifest['actor']['kind']!r} policy, not a steered wave")
            base, x = manifest["env"]["kwargs"]["base_gait"], tensors["x"].double().numpy()
        except (PolicyFileError, ValueError, KeyError, TypeError) as err:
            raise ValueError(f"{path}: not a wave policy folder ({err})") from None
    else:
        try:
            result = json.loads(Path(path).read_text())
            base, x = result["config"]["base_gait"], np.asarray(result["x"], float)
        except (OSError, ValueError, KeyError, TypeError) as err:
            raise ValueError(f"{path}: not a wave search's result.json ({err})") from None
    if x.shape != (RESIDUAL_DIM,) or not np.all(np.abs(x) <= 1.0):
        raise ValueError(f"{path}: x must be {RESIDUAL_DIM} numbers in [-1, 1], got {x.tolist()!r}")
    return base, x


class WaveEpisodes:
    """The steered wave ``x`` as a policy on CobraCPG-v0 (the 43 CPG inputs): its mean return.
    With ``cfg.over``, the shipped residual gait with ``x`` as its base offset (its actor on top)."""

    def __init__(self, cfg: SearchConfig, terrain_seeds: tuple[int, int]):
        from cobra_local_nav.learning.rollout import deterministic, make_env, shipped_worker
        from cobra_local_nav.residual import ResidualWave
        self.terrain_seeds = tuple(int(v) for v in terrain_seeds)
        if cfg.over is not None:
            from cobra_local_nav.library import policies_dir
            from cobra_local_nav.policy_files import load_policy
            action = load_policy(policies_dir() / cfg.over, {"kind": "gait"})[1]["env"]["kwargs"].get("action")
            if action != "residual":
                raise ValueError(f"wave search over {cfg.over!r}: a residual gait is searched over "
                                 f"(its env action 'residual'), not action {action!r}")
            worker, _ = shipped_worker(cfg.over, cfg.terrain, cfg.episode_time)
            self.env, self.policy = worker.env, deterministic(worker)
            self.wave = self.env.get_wrapper_attr("residual")          # the env's ResidualWave: its offset is x
            self.origin = np.array(self.wave.offset, float)
        else:
            self.env = make_env({"id": "CobraCPG-v0", "kwargs": {"tactile": False, "action": "full", "terrain": cfg.terrain,
                                                                 "terrain_seeds": list(terrain_seeds),
                                                                 "episode_time": cfg.episode_time}})
            self.wave = ResidualWave(cfg.base_gait, scale=1.0, yaw_offset=YAW_OFFSET)
            self.origin = np.zeros(RESIDUAL_DIM)
        self.base_gait, self.over = cfg.base_gait, cfg.over
        self.env_steps = 0                          # policy steps run, over all candidates

    def returns(self, x: np.ndarray, seeds) -> list[float]:
        from cobra_local_nav.learning.episodes import run_episodes
        if self.over is None:
            episodes = run_episodes(self.env, wave_policy(self.base_gait, x), seeds)
        else:                                       # the field of each episode from its seed, in the range
            self.wave.offset = np.clip(np.asarray(x, float), -1.0, 1.0)
            lo, hi = self.terrain_seeds
            episodes = run_episodes(self.env, self.policy, [(lo + s % (hi - lo + 1), s) for s in seeds])
        self.env_steps += sum(e["length"] for e in episodes)
        return [e["return"] for e in episodes]

    def inputs_going_left(self, x: np.ndarray):
        """(R, omega, theta, delta) of the wave ``x`` (the learned correction at 0), goal to the left."""
        if self.over is None:
            return self.wave.inputs(self.wave.base(0, 0, 0, 0, 1), x)
        wave = copy.deepcopy(self.wave)
        wave.offset = np.asarray(x, float)
        wave.reset()
        return wave.inputs(wave.base(0, 0, 0, 0, 1), np.zeros(RESIDUAL_DIM))


def search(cfg: SearchConfig, out: Path, terrain_seeds: tuple[int, int], log=print) -> dict:
    """Run CMA-ES; writes ``out``/search.csv (per generation) and result.json; returns the result."""
    import time
    import cma
    cfg.check()
    started = time.monotonic()
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    runner = WaveEpisodes(cfg, terrain_seeds)
    options = {"bounds": [-1.0, 1.0], "popsize": cfg.popsize, "seed": cfg.seed + 1, "verbose": -9}
    if cfg.stds is not None:
        options["CMA_stds"] = list(cfg.stds)
    start = runner.origin if cfg.x0 is None else np.asarray(cfg.x0, float)
    es = cma.CMAEvolutionStrategy(start, cfg.sigma0, options)
    rows, best = [], (-np.inf, start)
    with open(out / "search.csv", "w", newline="") as f:
        writer = csv.DictWriter(f, ["generation", "best", "mean", "preset", "start", "sigma", "x_mean"])
        writer.writeheader()
        for g in range(cfg.generations):
            seeds = [1_000_000 * (cfg.seed + 1) + g * cfg.episodes + k for k in range(cfg.episodes)]
            xs = es.ask()
            scores = [float(np.mean(runner.returns(np.asarray(x), seeds))) for x in xs]
            preset = float(np.mean(runner.returns(runner.origin, seeds)))   # the preset (or gait), same episodes
            at_start = preset if cfg.x0 is None else float(np.mean(runner.returns(start, seeds)))   # and x0
            es.tell(xs, [-s for s in scores])
            i = int(np.argmax(scores))
            if scores[i] > best[0]:
                best = (scores[i], np.asarray(xs[i]))
            row = {"generation": g, "best": round(max(scores), 3), "mean": round(float(np.mean(scores)), 3),
                   "preset": round(preset, 3), "start": round(at_start, 3), "sigma": round(float(es.sigma), 4),
                   "x_mean": json.dumps([round(float(v), 4) for v in es.mean])}
            writer.writerow(row)
            f.flush()
            rows.append(row)
            write_result(out, cfg, terrain_seeds, runner, es.mean, best, g + 1, time.monotonic() - started)
            log(f"generation {g + 1}/{cfg.generations}: best {row['best']:.1f}, mean {row['mean']:.1f}, "
                f"preset {preset:.1f}" + ("" if cfg.x0 is None else f", start {at_start:.1f}")
                + f" on the same {cfg.episodes} episodes, sigma {es.sigma:.3f}")
    return write_result(out, cfg, terrain_seeds, runner, es.mean, best, cfg.generations, time.monotonic() - started)


def write_result(out: Path, cfg: SearchConfig, terrain_seeds, runner: WaveEpisodes, mean, best, done: int,
                 wall_s: float) -> dict:
    """result.json: the distribution's mean (less lucky than the best draw) as the wave, after
    ``done`` generations. Written after every generation (atomically), so that a search cut off
    by a session's end leaves a wave that ``x0`` carries on from."""
    x = np.asarray(mean)
    R, omega, theta, delta = runner.inputs_going_left(x)
    result = {"config": asdict(cfg), "terrain_seeds": list(terrain_seeds), "generations_done": done,
              "env_steps": runner.env_steps, "wall_s": round(wall_s, 1), "x": [float(v) for v in x],
              "best_draw": {"return": best[0], "x": [float(v) for v in best[1]]},
              "cpg_inputs_going_left": {"R": R.tolist(), "omega": omega.tolist(), "theta": theta.tolist(),
                                        "delta": delta.tolist()}}
    tmp = out / "result.json.tmp"
    tmp.write_text(json.dumps(result, indent=1))
    tmp.replace(out / "result.json")
    return result


def scan(cfg: SearchConfig, out: Path, terrain_seeds: tuple[int, int], step: float, log=print) -> list[dict]:
    """How sensitive the steered preset is to each wave field: x = +step and -step on one field
    at a time (the rest 0), against x = 0 on the same ``cfg.episodes`` episodes (common random
    numbers), as a paired difference with its standard error. Writes ``out``/scan.csv."""
    from cobra_local_nav.gaits import FIELDS
    from cobra_local_nav.learning.episodes import paired
    cfg.check()
    if not 0 < step <= 1:
        raise ValueError(f"wave scan: 0 < step <= 1, got {step!r}")
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    runner = WaveEpisodes(cfg, terrain_seeds)
    seeds = [1_000_000 * (cfg.seed + 1) + k for k in range(cfg.episodes)]
    preset = runner.returns(runner.origin, seeds)
    rows = []
    for k, field in enumerate(list(FIELDS) + ["yaw_offset"]):
        for sign in (1.0, -1.0):
            x = runner.origin.copy()
            x[k] = np.clip(x[k] + sign * step, -1.0, 1.0)
            d = paired(runner.returns(x, seeds), preset)
            rows.append({"field": field, "x": round(sign * step, 4), "return": round(float(np.mean(preset)) + d["diff"], 3),
                         "preset": round(float(np.mean(preset)), 3), "diff": round(d["diff"], 3),
                         "sem": round(d["sem"], 3), "z": round(d["z"], 2)})
            log(f"{field} {sign * step:+.3f}: {rows[-1]['return']:.1f} against the preset's {rows[-1]['preset']:.1f}, "
                f"{d['diff']:+.1f} ± {d['sem']:.1f} (z {d['z']:.1f})")
    with open(out / "scan.csv", "w", newline="") as f:
        writer = csv.DictWriter(f, list(rows[0]))
        writer.writeheader()
        writer.writerows(rows)
    return rows



def plot_search(rows: list[dict], out_png: Path, title: str) -> None:
    """curves.png of a search (or a chain of them): per generation, the candidates' best and
    mean return beside the preset's and the start's (x0), each on that generation's episodes."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    gens = list(range(1, len(rows) + 1))
    fig, ax = plt.subplots(figsize=(6, 3.5))
    for key, label in (("best", "best candidate"), ("mean", "mean candidate"), ("preset", "the scripted preset"),
                       ("start", "the search's start (x0)")):
        ax.plot(gens, [float(r[key]) for r in rows], "o-" if key in ("mean", "preset") else "-", label=label, ms=3)
    for g, (a, b) in enumerate(zip(rows, rows[1:]), start=1):
        if a["search"] != b["search"]:
            ax.axvline(g + 0.5, color="grey", lw=0.5)        # a search carried on from the last one's mean
    ax.set_xlabel("CMA-ES generation (grey: a search carried on from the last mean)")
    ax.set_ylabel("mean episode return (r1 + r2)")
    ax.set_title(title)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out_png, dpi=100)
    plt.close(fig)


def export_wave(searches: list, dest: Path, name: str) -> dict:
    """A search's wave as a shipped policy folder ``dest``: the steered base gait with the fixed
    correction x (library.steered_wave: action kind ``steered_wave``, no network). ``searches``
    are the search folders in order, each carried on from the one before (its x0 is that one's
    x, checked): the last one's mean is the wave, and their logs together are its progress.csv
    and curves.png, their configs its config.yaml. Returns the manifest (what justifies shipping
    it is measured apart, on held-out fields: evaluate.py generalization)."""
    import torch
    import yaml
    from cobra_local_nav.policy_files import save_policy
    from cobra_sim import mdp
    results, rows, runs = [], [], []
    for k, folder in enumerate(Path(f) for f in searches):
        base, x = load_wave(folder / "result.json")
        result = json.loads((folder / "result.json").read_text())
        cfg = {"x0": None, **result["config"]}            # searches before x0 existed started at the preset
        if cfg.get("over"):
            raise ValueError(f"{folder}: a search under the trained gait {cfg['over']!r}; its wave is that gait's "
                             "base_offset, exported with the gait (export_offset), not a steered wave of its own")
        done = result.get("generations_done", cfg["generations"])      # written once, at the end, before it existed
        result["config"] = cfg
        if results:
            before = results[-1]
            if cfg["base_gait"] != before["config"]["base_gait"] or cfg["terrain"] != before["config"]["terrain"] \
                    or cfg["x0"] is None or not np.allclose(cfg["x0"], before["x"], atol=1e-9):
                raise ValueError(f"{folder}: not carried on from {searches[k - 1]} (its x0 is not that search's x, "
                                 "or its gait or terrain differ)")
        log = list(csv.DictReader(open(folder / "search.csv")))
        if len(log) != done:
            raise ValueError(f"{folder}: search.csv has {len(log)} generations, result.json {done}")
        rows += [{"search": k, **{"start": r["preset"], **r}} for r in log]   # start: x0's return (the preset's before x0)
        per_generation = cfg["popsize"] + 1 + (cfg["x0"] is not None)     # the candidates, the preset, the start
        runs.append({**cfg, "folder": folder.name, "generations_done": done,
                     "episodes_run": done * per_generation * cfg["episodes"],
                     "env_steps": result.get("env_steps"), "wall_s": result.get("wall_s")})   # both counted since 2026-12-17
        results.append(result)
    last = results[-1]
    cfg = last["config"]
    walls, steps = [r["wall_s"] for r in runs], [r["env_steps"] for r in runs]
    manifest = {"name": name, "kind": "gait", "terrains": [cfg["terrain"]], "seed": cfg["seed"],
                "steps": None if None in steps else sum(steps), "episodes": sum(r["episodes_run"] for r in runs),
                "final_eval_return": float(rows[-1]["mean"]),          # the last generation's mean candidate
                "obs_dim": mdp.STATE_DIM, "act_dim": RESIDUAL_DIM, "hidden": [], "actor": {"kind": "steered_wave"},
                "env": {"id": "CobraCPG-v0", "kwargs": {"tactile": False, "action": "steered_wave",
                                                         "base_gait": cfg["base_gait"], "yaw_offset": YAW_OFFSET,
                                                         "episode_time": cfg["episode_time"],
                                                         "terrain_seeds": last["terrain_seeds"], "terrain": cfg["terrain"]}},
                "wall_s": None if None in walls else round(sum(walls), 1), "searches": runs}
    save_policy(dest, {"x": torch.as_tensor(np.asarray(last["x"]), dtype=torch.float64)}, manifest)
    with open(dest / "progress.csv", "w", newline="") as f:
        writer = csv.DictWriter(f, list(rows[0]))
        writer.writeheader()
        writer.writerows(rows)
    (dest / "config.yaml").write_text(yaml.safe_dump({"wave_searches": [r["config"] for r in results]}, sort_keys=False))
    plot_search(rows, dest / "curves.png", f"{name}: CMA-ES over the {cfg['base_gait']} wave on {cfg['terrain']}")
    return json.loads((dest / "manifest.json").read_text())


def export_offset(search_dir: Path, dest: Path, name: str) -> dict:
    """A search under a trained gait (``over``) as a policy folder ``dest``: that gait's actor and
    weights, with the search's mean x as its env's ``base_offset`` and the search's terrain as its
    own; progress.csv and curves.png are the search's log, config.yaml its config. The gait's
    training is counted in (steps, wall time, sessions) and the search beside it. Returns the
    manifest; what justifies shipping it is measured apart, on held-out fields."""
    import shutil
    import yaml
    from cobra_local_nav.library import policies_dir
    from cobra_local_nav.policy_files import load_policy, save_policy
    search_dir, dest = Path(search_dir), Path(dest)
    result = json.loads((search_dir / "result.json").read_text())
    cfg = result["config"]
    if not cfg.get("over"):
        raise ValueError(f"{search_dir}: not a search under a trained gait (train.py wave --over)")
    tensors, gait = load_policy(policies_dir() / cfg["over"], {"kind": "gait"})
    log = list(csv.DictReader(open(search_dir / "search.csv")))
    if len(log) != result["generations_done"]:
        raise ValueError(f"{search_dir}: search.csv has {len(log)} generations, result.json {result['generations_done']}")
    search = {"over": cfg["over"], "generations_done": result["generations_done"],
              "episodes_run": result["generations_done"] * (cfg["popsize"] + 1 + (cfg["x0"] is not None)) * cfg["episodes"],
              "env_steps": result["env_steps"], "wall_s": result["wall_s"]}
    kwargs = {**gait["env"]["kwargs"], "terrain": cfg["terrain"], "base_offset": [float(v) for v in result["x"]]}
    manifest = {k: v for k, v in gait.items() if k not in ("commit", "date", "sha256", "test")}
    manifest.update({"name": name, "terrains": [cfg["terrain"]], "teacher": cfg["over"], "env": {**gait["env"], "kwargs": kwargs},
                     "steps": (gait.get("steps") or 0) + result["env_steps"],
                     "final_eval_return": float(log[-1]["mean"]),          # the last generation's mean candidate
                     "wall_s": round(float(gait.get("wall_s") or 0.0) + result["wall_s"], 1),
                     "sessions": int(gait.get("sessions") or 1) + 1, "offset_search": search,   # the search: one more
                     "episodes": search["episodes_run"]})          # the search's (the gait's own are in its steps)
    if dest.exists():
        shutil.rmtree(dest)
    save_policy(dest, tensors, manifest)
    rows = [{"search": 0, **r} for r in log]
    with open(dest / "progress.csv", "w", newline="") as f:
        writer = csv.DictWriter(f, list(rows[0]))
        writer.writeheader()
        writer.writerows(rows)
    (dest / "config.yaml").write_text(yaml.safe_dump({"wave_searches": [cfg]}, sort_keys=False))
    plot_search(rows, dest / "curves.png", f"{name}: CMA-ES over {cfg['over']}'s base offset on {cfg['terrain']}")
    return json.loads((dest / "manifest.json").read_text())
