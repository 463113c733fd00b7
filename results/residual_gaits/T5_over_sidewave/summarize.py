"""Session 38's three residual runs on T5 from their progress.csv (this folder, lags_small/ and
../T5_wave_steer/): each selection return (20 deterministic episodes on training fields; step 0
is the base), the selections' mean after step 0 against the base, and the training episodes'
return averaged over each 10000 steps; then the step-60000 actor of this folder's run on 40
held-out T5 episodes, paired with the other methods of heldout/heldout_T5_step60000.json.

    .venv/bin/python results/residual_gaits/T5_over_sidewave/summarize.py
"""
import csv
import json
from pathlib import Path

import numpy as np

from cobra_local_nav.learning.episodes import paired

HERE = Path(__file__).resolve().parent
RUNS = {"over sidewave_T3": HERE, "over sidewave_T3, lags at 0.05": HERE / "lags_small",
        "over wave_T5, omega and the yaw offset": HERE.parent / "T5_wave_steer"}


def curve(run: Path) -> None:
    rows = list(csv.DictReader(open(run / "progress.csv")))
    sel = {int(r["env_steps"]): float(r["eval_return"]) for r in rows if r["eval_return"] not in ("", "nan")}
    later = [v for s, v in sel.items() if s > 0]
    print("  selections:", " ".join(f"{s}:{v:.1f}" for s, v in sorted(sel.items())))
    print(f"  after step 0: mean {np.mean(later):.1f} over {len(later)}, {np.mean(later) / sel[0]:.2f}x the base")
    train = {}
    for r in rows:
        if r["return_mean"] not in ("", "nan"):
            train.setdefault(int(r["env_steps"]) // 10000, []).append(float(r["return_mean"]))
    print("  training return by 10000 steps:", " ".join(f"{k * 10000}+:{np.mean(v):.1f}" for k, v in sorted(train.items())))
    print(f"  last row: {rows[-1]['env_steps']} steps, {float(rows[-1]['wall_s']) / 3600:.2f} h")


def heldout() -> None:
    cells = json.loads((HERE / "heldout" / "heldout_T5_step60000.json").read_text())["returns"]
    ours = cells["M5"]["T5"]["returns"]
    print(f"\nthe step-60000 actor on held-out T5: {np.mean(ours):.1f}")
    for method in ("sidewave_T3", "scripted_lateral_rolling", "wave_T5"):
        theirs = cells[method]["T5"]["returns"]
        p = paired(ours, theirs)
        print(f"  {method}: {np.mean(theirs):.1f}, the actor's difference {p['diff']:+.1f} ± {p['sem']:.1f} (z {p['z']:.1f})")


if __name__ == "__main__":
    for name, run in RUNS.items():
        print(name)
        curve(run)
    heldout()
