"""Pair B (sidewave_T3 on descents, residual_T6 on the level) on draft 2's 40 held-out episodes a P:
the library with sidewave_T3 as M3, its per-patch oracle, the whole-skin switch and the per-joint
switch at 17 degrees (phase shared and independent), beside the singles of premise_40.json and
the earlier files on the same episodes (checked). Run: .venv/bin/python results/adaptors_compatible/pairB/table.py"""
import json
from pathlib import Path

import numpy as np

from cobra_local_nav.learning.episodes import paired

HERE = Path(__file__).resolve().parent
RESULTS = HERE.parent.parent
P = [f"P{i}" for i in range(1, 7)]
LIB = ["residual_T1", "residual_T2", "sidewave_T3", "residual_T4", "wave_T5", "residual_T6"]
FILES = {                                   # name: (file, method in it; None: the file's one method)
    **{g: (RESULTS / "terrain_design/patchwork/premise_40.json", g)
       for g in ["residual_T1", "residual_T2", "residual_T4", "wave_T5", "residual_T6", "oracle"]},
    "sidewave_T3": (HERE.parent / "single_sidelag_T3_from_T6_40.json", None),    # the same wave
    "sidelag_T6": (HERE.parent / "single_sidelag_T6_40.json", None),
    "old_skin_switch": (RESULTS / "adaptors_skin_switch/skin_switch_40.json", None),
    "oracle_v2": (HERE / "oracle_v2.json", None), "skin_B": (HERE / "skin_B.json", None),
    "joint_B_shared": (HERE / "joint_B_t17_shared.json", None), "joint_B_indep": (HERE / "joint_B_t17_indep.json", None),
}
cells, episodes = {}, set()
for name, (path, method) in FILES.items():
    data = json.loads(path.read_text())
    episodes.add(json.dumps(data["episodes"]))
    returns = data["returns"][method or next(iter(data["returns"]))]
    cells[name] = {t: np.array(returns[t]["returns"]) for t in P}
if len(episodes) != 1:
    raise SystemExit("the files ran different episodes")

print("| run | " + " | ".join(P) + " | pooled |")
print("|---" * (len(P) + 2) + "|")
for m in LIB + ["oracle", "oracle_v2", "old_skin_switch", "skin_B", "joint_B_shared", "joint_B_indep", "sidelag_T6"]:
    print(f"| {m} | " + " | ".join(f"{cells[m][t].mean():.1f}" for t in P)
          + f" | {np.concatenate([cells[m][t] for t in P]).mean():.1f} |")
for m in ["skin_B", "joint_B_shared", "joint_B_indep"]:
    row = []
    for t in P:
        best = max(LIB, key=lambda g: cells[g][t].mean())
        d, o = paired(cells[m][t], cells[best][t]), paired(cells[m][t], cells["oracle_v2"][t])
        row.append(f"{t}: {cells[m][t].mean() / cells[best][t].mean():.2f}x {best} (z {d['z']:.1f}), "
                   f"{cells[m][t].mean() / cells['oracle_v2'][t].mean():.2f}x oracle (z {o['z']:.1f})")
    print(m, "\n  " + "\n  ".join(row))
