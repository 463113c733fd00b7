"""A cell of Table 1 on T7 or T8 (evaluate.py generalization's own cell: a policy as its own env
runs it) over the 160 held-out episodes of many.py, with the start shifted by a rounding-sized
amount: after each episode's reset (the settling included) the robot's x moves by 1e-9 m times
a normal draw of generator ``k`` (session 42). Draw 0 shifts nothing: it is ../gen_T78_*.json's
returns (what many.py's own run gave again). Each draw k > 0 is another realization of the same
episodes, as a different rounding gives one (many.py):

    .venv/bin/python chaos.py TERRAIN METHOD K    # writes chaos_<TERRAIN>_<METHOD>_<K>.json here
    .venv/bin/python chaos.py report              # chaos.txt: each cell's draws, their mean and C2

About 0.7 s an episode for a gait, 2 s for the Adaptors, on one core.
"""
import json
import sys
import time
from pathlib import Path

import mujoco
import numpy as np
import torch

torch.set_num_threads(1)
HERE = Path(__file__).resolve().parent
SHIFT_M = 1e-9


def shifted(k: int) -> None:
    """From now on in this process, after each reset of a CobraTerrainEnv that names the
    episode's field (run_episodes' resets; not the one that builds the env), the settling
    included, the robot's free joint x moves by SHIFT_M x N(0, 1) of generator k."""
    from cobra_sim.env import CobraTerrainEnv
    rng, reset = np.random.default_rng(k), CobraTerrainEnv.reset

    def reset_shifted(self, *, seed=None, options=None):
        out = reset(self, seed=seed, options=options)
        if options and options.get("terrain_seed") is not None:
            self.sim.data.qpos[0] += SHIFT_M * rng.standard_normal()
            mujoco.mj_forward(self.sim.model, self.sim.data)
        return out
    CobraTerrainEnv.reset = reset_shifted


def run(terrain: str, method: str, k: int) -> list[float]:
    """The returns of evaluate.py generalization's cell of ``method`` on ``terrain``, draw k."""
    from cobra_bringup.evaluation.generalization import cell
    from many import episodes
    if k:
        shifted(k)
    return cell((method, terrain, episodes()))[2]


def ratio_interval(a, b, n: int = 2000) -> tuple[float, float]:
    """The 2.5 and 97.5 percentiles of mean(a) / mean(b) over the episodes resampled in pairs
    (a bootstrap of n draws, generator 0)."""
    idx = np.random.default_rng(0).integers(0, len(a), (n, len(a)))
    return tuple(np.percentile(a[idx].mean(axis=1) / b[idx].mean(axis=1), [2.5, 97.5]))


def report() -> str:
    from cobra_local_nav.learning.episodes import paired
    from many import recorded
    runs = {}
    for f in sorted(HERE.glob("chaos_T*_*_*.json")):
        terrain, rest = f.stem.removeprefix("chaos_").split("_", 1)
        method, k = rest.rsplit("_", 1)
        cell = runs.setdefault(terrain, {}).setdefault(method, {0: np.array(recorded("gen", method, terrain))})
        cell[int(k)] = np.array(json.loads(f.read_text()))
    lines = []
    for terrain, cells in runs.items():
        lines += [f"{terrain}:", "", "| method | draw 0 (Table 1) | draws 1.. | mean of the draws | "
                  "draw 0 - the others' mean ± sem | z |", "|---|---|---|---|---|---|"]
        for m, d in cells.items():
            others = [d[k] for k in sorted(d) if k]
            p = paired(d[0], np.mean(others, axis=0))                # per episode
            lines.append(f"| {m} | {d[0].mean():.1f} | {', '.join(f'{o.mean():.1f}' for o in others)} | "
                         f"{np.mean([d[k] for k in d], axis=0).mean():.1f} | {p['diff']:+.1f} ± {p['sem']:.1f} | {p['z']:.1f} |")
        means = {m: np.mean([d[k] for k in sorted(d)], axis=0) for m, d in cells.items()}   # per episode, over the draws
        if "adaptive" in means:
            lines += ["", f"C2 on {terrain} over the draws (each episode's return averaged over a method's draws):", "",
                      "| Mi | draws | decSAC / Mi | its 95 % interval (episodes resampled) | decSAC - Mi ± sem | z |",
                      "|---|---|---|---|---|---|"]
            for m in sorted(set(means) - {"adaptive"}, key=lambda m: -means[m].mean()):
                p = paired(means["adaptive"], means[m])
                lo, hi = ratio_interval(means["adaptive"], means[m])
                lines.append(f"| {m} | {len(cells[m])} (decSAC {len(cells['adaptive'])}) | {p['ratio']:.3f} | "
                             f"{lo:.2f}-{hi:.2f} | {p['diff']:+.1f} ± {p['sem']:.1f} | {p['z']:.1f} |")
        lines.append("")
    return "\n".join(lines)


if __name__ == "__main__":
    sys.path.insert(0, str(HERE))
    if sys.argv[1] == "report":
        text = report()
        (HERE / "chaos.txt").write_text(text + "\n")
        print(text)
        raise SystemExit
    terrain, method, k = sys.argv[1], sys.argv[2], int(sys.argv[3])
    t0 = time.time()
    ret = run(terrain, method, k)
    (HERE / f"chaos_{terrain}_{method}_{k}.json").write_text(json.dumps(ret))
    print(terrain, method, k, f"{np.mean(ret):.1f}", f"{time.time() - t0:.0f} s", file=sys.stderr)
