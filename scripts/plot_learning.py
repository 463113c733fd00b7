#!/usr/bin/env python3
"""The training curves of the shipped policies, paper Fig. 9: left, phase 1 (M1-M6 and the
residual gaits on their terrains); right, phase 2 and the baselines (decSAC = adaptive, SAC, CPG, DR, Tac, RJ and the
softmax ablation). Read from each policy folder's progress.csv (the trainers' CSV: the mean
return of the last 20 training episodes, and the deterministic evaluations).

    python3 scripts/plot_learning.py                   # -> results/learning_curves.png
    python3 scripts/plot_learning.py --table           # and the manifests' test returns

--table prints, per shipped policy, what scripts/train.py measured at the end of its run on
the held-out test episodes (seeds 20000-20009 of its training env): its return and success
rate beside the best scripted gait's on the same episodes. A CMA-ES wave (wave_*) has a row
with the episodes its searches ran and no test (evaluate.py measures it: results/library/).
"""

from __future__ import annotations

import argparse
import csv
import sys
from pathlib import Path

from _bootstrap import ROOT

POLICIES = ROOT / "ros_ws" / "src" / "cobra_local_nav" / "policies"


def search_log(folder: Path) -> bool:
    """Whether a policy's progress.csv is a CMA-ES search's log (one row per generation, from
    wave_search.export_wave or export_offset), not a training curve over env steps."""
    path = folder / "progress.csv"
    return path.is_file() and path.open().readline().startswith("search,")


RESIDUALS = sorted(d for d in POLICIES.glob("residual_*") if d.is_dir())
LEFT = [f"M{i}" for i in range(1, 7)] + [d.name for d in RESIDUALS if not search_log(d)]
# CMA-ES waves, and a residual gait's offset found by one: a table row, no curve (their log is per
# generation: their own curves.png)
WAVES = sorted(d.name for d in POLICIES.glob("wave_*") if d.is_dir()) + [d.name for d in RESIDUALS if search_log(d)]
RIGHT = ["adaptive", "sac", "cpg", "dr", "tac", "rj", "adaptive_softmax"]
LABEL = {"adaptive": "decSAC (ours)", "sac": "SAC (centralized)", "adaptive_softmax": "softmax mixture",
         "rj": "RJ (summed over 0.1 s steps: 5x the r1 terms)"}


def curve(name: str):
    path = POLICIES / name / "progress.csv"
    if not path.is_file():
        return None
    rows = list(csv.DictReader(open(path)))
    return [int(r["env_steps"]) for r in rows], [float(r["return_mean"]) for r in rows]


def manifest_table() -> str:
    import json
    lines = ["| policy | trained on | steps | wall (min) | sessions | test return | success | best scripted (return) | ratio |",
             "|---|---|---|---|---|---|---|---|---|"]
    for name in LEFT + WAVES + RIGHT:
        path = POLICIES / name / "manifest.json"
        if not path.is_file():
            lines.append(f"| {name} | not shipped | | | | | | | |")
            continue
        m = json.loads(path.read_text())
        test = m.get("test", {})
        pol = test.get("policy", {})
        scripted = {k: v["return"] for k, v in test.items() if k.startswith("scripted_")}
        best = max(scripted, key=scripted.get) if scripted else None
        ratio = f"{pol['return'] / scripted[best]:.2f}" if best and scripted[best] > 0 else ""
        steps = m["steps"] if m["steps"] is not None else f"{m.get('episodes')} episodes"
        wall = f"{m['wall_s'] / 60:.0f}" if m.get("wall_s") is not None else "not recorded"
        lines.append(f"| {name} | {'+'.join(m['terrains'])} | {steps} | {wall} | "
                     f"{m.get('sessions', 'not recorded' if m['steps'] is None else 1)} | "
                     f"{pol.get('return', float('nan')):.1f} | {pol.get('success', float('nan')):.1f} | "
                     + (f"{best.removeprefix('scripted_')} ({scripted[best]:.1f})" if best else "n/a") + f" | {ratio} |")
    return "\n".join(lines)


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--out", type=Path, default=ROOT / "results" / "learning_curves.png")
    p.add_argument("--table", action="store_true", help="print the manifests' test returns as markdown")
    args = p.parse_args(argv)
    if args.table:
        print(manifest_table())
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, 2, figsize=(11, 4), sharey=True)
    missing = []
    for ax, names, title in ((axes[0], LEFT, "phase 1: gait library (own terrain)"),
                             (axes[1], RIGHT, "phase 2 and baselines")):
        for name in names:
            c = curve(name)
            if c is None:
                missing.append(name)
                continue
            ax.plot(*c, label=LABEL.get(name, name))
        ax.set_title(title)
        ax.set_xlabel("env steps (policy steps; RJ: 0.1 s, others 0.5 s)")
        ax.legend(fontsize=8)
    axes[0].set_ylabel("training return (mean of the last 20 episodes)")
    if missing:
        fig.text(0.5, 0.005, f"not shipped: {', '.join(missing)}", ha="center", fontsize=8)
    fig.tight_layout()
    args.out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(args.out, dpi=100)
    print(f"wrote {args.out}" + (f" (missing: {missing})" if missing else ""))
    return 0


if __name__ == "__main__":
    sys.exit(main())
