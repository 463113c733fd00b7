"""The waves here against the shipped gaits on the held-out fields of T1-T8 (the report's episodes:
fields 100000-100039, reset seeds 30000-30039): each method of FILE against the best shipped
library gait of each terrain (results/evaluation.json), paired episode by episode:

    .venv/bin/python results/adaptors_compatible/heldout_table.py results/adaptors_compatible/heldout_T1T8_40.json
"""
import json
import sys
from pathlib import Path

from cobra_local_nav.learning.episodes import paired
from cobra_local_nav.library import LIBRARY_WAVE_T3

ROOT = Path(__file__).resolve().parents[2]
ours = json.loads(Path(sys.argv[1]).read_text())
report = json.loads((ROOT / "results" / "evaluation.json").read_text())["generalization"]
if (ours["seeds"], ours["terrain_seeds"]) != (report["seeds"], report["terrain_seeds"]):
    raise SystemExit("not the report's episodes: no paired comparison")
shipped = report["returns"]
check = ours["returns"].get("scripted_sidewinding", {})
for t, cell in check.items():                  # the same episodes give the same returns
    if cell["returns"] != shipped["scripted_sidewinding"][t]["returns"]:
        raise SystemExit(f"scripted_sidewinding on {t} differs from the report's: not the same episodes or code")
methods = [m for m in ours["returns"] if m != "scripted_sidewinding"]
print("| terrain | " + " | ".join(methods) + " | best of the new library | " +
      " | ".join(f"{m} - best | z" for m in methods) + " |")
print("|---|" + "---|" * (2 * len(methods) + 1 + len(methods)))
for t in [t for t in report["terrains"] if t in ours["returns"][methods[0]]]:
    best = max(LIBRARY_WAVE_T3, key=lambda g: shipped[g][t]["mean"])
    row = [f"{ours['returns'][m][t]['mean']:.1f} ± {ours['returns'][m][t]['sem']:.1f}" for m in methods]
    row.append(f"{best} ({shipped[best][t]['mean']:.1f})")
    for m in methods:
        d = paired(ours["returns"][m][t]["returns"], shipped[best][t]["returns"])
        row += [f"{d['diff']:+.1f} ± {d['sem']:.1f}", f"{d['z']:.1f}"]
    print(f"| {t} | " + " | ".join(row) + " |")
