#!/usr/bin/env python3
"""The shipped library and the scripted gaits on the held-out heightfields (the baseline of
docs/evaluation_protocol.md), from library.json beside this file, which is the output of

    python3 scripts/evaluate.py generalization --methods scripted_sidewinding \\
        scripted_lateral_rolling scripted_helical_rolling scripted_tumbling M1 M2 M3 M4 M5 M6 \\
        --terrains T1 T2 T3 T4 T5 T6 T7 T8 --episodes 40 --workers 1 --json > library.json

scripted_tumbling comes from tumbling_axial.json when it is there: the same command for
scripted_tumbling alone, after tumbling was steered along its body axis (gaits.yaml
``travel: axial``; docs/joint_control_and_gaits.md "Steering a scripted gait"). The tumbling
of library.json could not be steered.

Prints: the table (mean ± standard error), each terrain's best scripted gait and its paired
lead over the runner-up, each Mi against the best scripted gait on its own Ti (paired), and
the diagonal (is Mi the best of the library on Ti, and by how many paired standard errors).
Run: .venv/bin/python results/heldout_baseline/summarize.py (after scripts/test.py or
run_stack.py has built the workspace; or through scripts/ with the bootstrap's paths).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent

from cobra_local_nav.learning.episodes import paired
from cobra_bringup.evaluation.generalization import table, winners_table

data = json.loads((HERE / "library.json").read_text())
res = data["returns"]
if (HERE / "tumbling_axial.json").exists():
    res["scripted_tumbling"] = json.loads((HERE / "tumbling_axial.json").read_text())["returns"]["scripted_tumbling"]
terrains = [f"T{i}" for i in range(1, 9)]
scripted = [m for m in res if m.startswith("scripted_")]
library = [f"M{i}" for i in range(1, 7)]
print(f"held-out fields {data['terrain_seeds']}, reset seeds {data['seeds']}, "
      f"{res[scripted[0]]['T1']['n']} episodes per cell\n")
print(table(res, scripted + library, terrains))
print("\nBest scripted gait per terrain:\n")
print(winners_table(res, scripted, terrains))
print("\nMi against the best scripted gait on its own Ti (paired):\n")
print("| Mi | Ti | Mi | best scripted | ratio | diff | z |\n|---|---|---|---|---|---|---|")
for i, m in enumerate(library, 1):
    t = f"T{i}"
    best = max(scripted, key=lambda s: res[s][t]["mean"])
    d = paired(res[m][t]["returns"], res[best][t]["returns"])
    print(f"| {m} | {t} | {res[m][t]['mean']:.1f} | {best.removeprefix('scripted_')} {res[best][t]['mean']:.1f} | "
          f"{d['ratio']:.2f} | {d['diff']:+.1f} ± {d['sem']:.1f} | {d['z']:.1f} |")
print("\nDiagonal: Mi against the best other Mj on Ti (paired):\n")
print("| Ti | Mi | best other | diff | z | Mi best |\n|---|---|---|---|---|---|")
held = 0
for i, m in enumerate(library, 1):
    t = f"T{i}"
    other = max((o for o in library if o != m), key=lambda o: res[o][t]["mean"])
    d = paired(res[m][t]["returns"], res[other][t]["returns"])
    held += d["diff"] > 0
    print(f"| {t} | {m} {res[m][t]['mean']:.1f} | {other} {res[other][t]['mean']:.1f} | "
          f"{d['diff']:+.1f} ± {d['sem']:.1f} | {d['z']:.1f} | {'yes' if d['diff'] > 0 else 'no'} |")
print(f"\ndiagonal: Mi is the best of the library on Ti on {held} of 6 terrains")
