#!/usr/bin/env python3
"""The residual gaits on T1 (docs/residual_gaits.md): the selection returns along training
(white and pink exploration, and the base on the same 20 selection episodes), and the
held-out comparison, 40 paired episodes on fields 100000-100039, from heldout_T1.json:

    python3 scripts/evaluate.py generalization --methods M1 M2 scripted_sidewinding --terrains T1 \\
        --episodes 40 --policy M1=results/residual_gaits/white_T1/policy \\
        --policy M2=results/residual_gaits/pink_T1/policy --json > results/residual_gaits/heldout_T1.json

(M1 is the white-noise run, M2 the pink one: the names only label the folders.) Run:
.venv/bin/python results/residual_gaits/summarize.py
"""

import csv
import json
from pathlib import Path

HERE = Path(__file__).resolve().parent
from cobra_local_nav.learning.episodes import paired

runs = {"white": HERE / "white_T1", "pink": HERE / "pink_T1"}
evals, meta = {}, {}
for name, run in runs.items():
    rows = list(csv.DictReader(open(run / "progress.csv")))
    evals[name] = {int(r["env_steps"]): float(r["eval_return"]) for r in rows if r["eval_return"] not in ("", "nan")}
    meta[name] = json.loads((run / "policy" / "manifest.json").read_text())
base = meta["white"]["teacher_returns"]["scripted_sidewinding"]
print(f"Selection returns (20 episodes, training fields; the base, steered sidewinding, {base:.1f} on the same "
      "episodes):\n")
steps = sorted(set(evals["white"]) | set(evals["pink"]))
print("| env steps | white | white / base | pink | pink / base |\n|---|---|---|---|---|")
for s in steps:
    w, p = evals["white"].get(s), evals["pink"].get(s)
    cell = lambda v: ("", "") if v is None else (f"{v:.1f}", f"{v / base:.2f}")  # noqa: E731
    print(f"| {s} | {' | '.join(cell(w))} | {' | '.join(cell(p))} |")
for name, m in meta.items():
    print(f"\n{name}: shipped actor from step {m['selected_step']} (selection {m['best_eval_return']:.1f}); "
          f"{m['steps']} env steps, {m['wall_s'] / 3600:.2f} h of training wall time, {m.get('sessions', 1)} session(s)")
held = HERE / "heldout_T1.json"
if held.is_file():
    res = json.loads(held.read_text())["returns"]
    ref = res["scripted_sidewinding"]["T1"]
    print(f"\nHeld-out T1 (fields {json.loads(held.read_text())['terrain_seeds']}, {ref['n']} paired episodes):\n")
    print("| method | return | / scripted | paired diff | z |\n|---|---|---|---|---|")
    print(f"| scripted_sidewinding | {ref['mean']:.1f} ± {ref['sem']:.1f} | 1.00 | | |")
    for label, key in (("residual, white", "M1"), ("residual, pink", "M2")):
        c = res[key]["T1"]
        d = paired(c["returns"], ref["returns"])
        print(f"| {label} | {c['mean']:.1f} ± {c['sem']:.1f} | {d['ratio']:.2f} | {d['diff']:+.1f} ± {d['sem']:.1f} | "
              f"{d['z']:.1f} |")
    d = paired(res["M1"]["T1"]["returns"], res["M2"]["T1"]["returns"])
    print(f"\nwhite - pink: {d['diff']:+.1f} ± {d['sem']:.1f} (z {d['z']:.1f})")
