"""4 m patches (worlds_patch4.yaml) with sidewave_T3 as M3, 40 held-out episodes a P (premise_40.json's):
the library's oracle, its six gaits alone, the whole-skin and per-joint switches over pair B.
Run: .venv/bin/python results/adaptors_compatible/patch4_v2/table.py"""
import json
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
P = [f"P{i}" for i in range(1, 7)]
cells = {}
for f in sorted(HERE.glob("*.json")):
    d = json.loads(f.read_text())["returns"]
    (m, c), = d.items()
    cells[f.stem] = {t: np.array(v["returns"]) for t, v in c.items()}
singles = ["residual_T1", "residual_T2", "sidewave_T3", "residual_T4", "wave_T5", "residual_T6"]
print("| run | " + " | ".join(P) + " | pooled |")
print("|---" * (len(P) + 2) + "|")
for m in ["oracle"] + singles + ["skin_B", "joint_B_t17_shared"]:
    print(f"| {m} | " + " | ".join(f"{cells[m][t].mean():.1f}" for t in P)
          + f" | {np.concatenate([cells[m][t] for t in P]).mean():.1f} |")


def z(a, b):
    d = a - b
    return d.mean() / (d.std(ddof=1) / np.sqrt(len(d)))


row = []
for t in P:
    best = max(singles, key=lambda g: cells[g][t].mean())
    row.append(f"| {t} | {best} | {cells[best][t].mean() / cells['oracle'][t].mean():.2f} | "
               f"{z(cells['oracle'][t], cells[best][t]):.1f} | {z(cells['skin_B'][t], cells[best][t]):.1f} | "
               f"{z(cells['joint_B_t17_shared'][t], cells[best][t]):.1f} | "
               f"{z(cells['joint_B_t17_shared'][t], cells['skin_B'][t]):.1f} |")
print("\n| P | best single | single / oracle | z oracle - single | z skin_B - single | z joint - single | z joint - skin_B |")
print("|---|---|---|---|---|---|---|")
print("\n".join(row))
