"""A screening's cells side by side (FOLDER: run_40.py's files, one method each, the same
episodes): each file's mean a P and pooled, and the best of the single gaits against the oracle:

    .venv/bin/python results/adaptors_compatible/screen_table.py results/adaptors_compatible/patch4
"""
import json
import sys
from pathlib import Path

from cobra_bringup.evaluation.patches import ORACLES, SWITCHES

runs = {}
for f in sorted(Path(sys.argv[1]).glob("*.json")):
    data = json.loads(f.read_text())
    (method, cells), = data["returns"].items()
    runs[f.stem] = (method, cells, data["episodes"])
if len({json.dumps(eps) for _, _, eps in runs.values()}) != 1:
    raise SystemExit("the files ran different episodes")
terrains = sorted(next(iter(runs.values()))[1])
pooled = lambda cells: sum(sum(cells[t]["returns"]) for t in terrains) / sum(cells[t]["n"] for t in terrains)
print("| run | " + " | ".join(terrains) + " | pooled |")
print("|---|" + "---|" * (len(terrains) + 1))
for name, (_, cells, _) in runs.items():
    print(f"| {name} | " + " | ".join(f"{cells[t]['mean']:.1f}" for t in terrains) + f" | {pooled(cells):.1f} |")
singles = {n: c for n, (m, c, _) in runs.items() if m not in SWITCHES + ORACLES}
if "oracle" in runs and singles:
    best = {t: max(singles, key=lambda n: singles[n][t]["mean"]) for t in terrains}
    print("| best single / oracle | " + " | ".join(
        f"{singles[best[t]][t]['mean'] / runs['oracle'][1][t]['mean']:.2f} ({best[t]})" for t in terrains) + " | |")
