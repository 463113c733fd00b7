"""Summarize the from-scratch gait runs (plain SAC, no teacher) in this folder.

    .venv/bin/python results/plain_sac_long/summarize.py        # prints the table, writes from_scratch.png

Reads each run's progress.csv and manifest.json (T1: this folder; T3, T5: the subfolders)
and its 40-episode evaluation, generalization_<T>.json, written by

    python3 scripts/evaluate.py generalization --methods M3 --terrains T3 --episodes 40 \
        --policy M3=results/plain_sac_long/T3 --json > results/plain_sac_long/T3/generalization_T3.json

It compares them with the shipped library and the scripted gaits on the same 40 episodes
(seeds 30000-30039, results/generalization_library.json). The selection returns in the
curve are the trainer's 10 selection episodes (seeds 10000+), not those 40.
"""
from __future__ import annotations

import csv
import json
import math
from pathlib import Path

import yaml

HERE = Path(__file__).resolve().parent
LIBRARY = HERE.parent / "generalization_library.json"
RUNS = {"T1": HERE, "T3": HERE / "T3", "T5": HERE / "T5"}      # all three ran config.yaml


def read_progress(run: Path, start_steps: int) -> tuple[list[int], list[float], float, float]:
    """(env steps and selection return at each evaluation row, the training return of the
    uniform random warm-up (the last 20 episodes at ``start_steps``), the run's wall s)."""
    with open(run / "progress.csv") as f:
        rows = list(csv.DictReader(f))
    evals = [(int(r["env_steps"]), float(r["eval_return"])) for r in rows
             if math.isfinite(float(r["eval_return"]))]
    warmup = next(float(r["return_mean"]) for r in rows if int(r["env_steps"]) == start_steps)
    return [s for s, _ in evals], [v for _, v in evals], warmup, float(rows[-1]["wall_s"])


def cell(table: dict, method: str, terrain: str) -> tuple[float, float]:
    """(mean, standard error) of one method on one terrain."""
    c = table["returns"][method][terrain]
    return c["mean"], c["std"] / math.sqrt(c["n"])


def main() -> None:
    library = json.loads(LIBRARY.read_text())
    scripted_gaits = [m for m in library["returns"] if m.startswith("scripted_")]
    start_steps = yaml.safe_load((HERE / "config.yaml").read_text())["train"]["start_steps"]
    rows, curves = [], {}
    for terrain, run in RUNS.items():
        if not (run / "progress.csv").exists():
            print(f"{terrain}: no run in {run}")
            continue
        manifest = json.loads((run / "manifest.json").read_text())
        steps, ret, warmup, wall = read_progress(run, start_steps)
        curves[terrain] = (steps, ret)
        gait = f"M{terrain[1]}"
        ours = cell(json.loads((run / f"generalization_{terrain}.json").read_text()), gait, terrain)
        shipped = cell(library, gait, terrain)
        best = max(scripted_gaits, key=lambda m: cell(library, m, terrain)[0])
        scripted = cell(library, best, terrain)
        rows.append((terrain, manifest["steps"], wall / 60, warmup, min(ret), max(ret),
                     manifest["selected_step"], ours, shipped, best.removeprefix("scripted_"), scripted))

    print("| terrain | steps | wall (min) | random warm-up return | selection returns (best at step) "
          "| from scratch, 40 eps | shipped Mi | best scripted | from scratch / scripted |")
    print("|---|---|---|---|---|---|---|---|---|")
    for t, n, w, warm, lo, hi, at, ours, shipped, best, scripted in rows:
        print(f"| {t} | {n} | {w:.0f} | {warm:.1f} | {lo:.1f}-{hi:.1f} ({at}) "
              f"| {ours[0]:.1f} ± {ours[1]:.1f} | {shipped[0]:.1f} ± {shipped[1]:.1f} | {best} {scripted[0]:.1f} ± {scripted[1]:.1f} "
              f"| {ours[0] / scripted[0]:.2f} |")

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(7, 4))
    for (terrain, (steps, ret)), row in zip(curves.items(), rows):
        line, = ax.plot([s / 1000 for s in steps], ret, label=f"{terrain}: selection return")
        ax.axhline(row[-1][0], color=line.get_color(), ls="--", lw=1,
                   label=f"{terrain}: best scripted ({row[-2]}), 40 test eps")
    ax.set_xlabel("env steps (thousands; 0.5 s each)")
    ax.set_ylabel("return (r1 + r2)")
    ax.set_title("Plain SAC from scratch (no teacher), 10 selection episodes per point")
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(HERE / "from_scratch.png", dpi=110)
    print(f"wrote {HERE / 'from_scratch.png'}")


if __name__ == "__main__":
    main()
