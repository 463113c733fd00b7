"""A screening's cells side by side (FOLDER: run_40.py's files, one method each, the same
episodes): each file's mean a P and pooled, and the best of the single gaits against the oracle;
with --paired, each oracle and switch against that best single gait, and each --pairs A:B, as
paired differences (± standard error, z), a P and pooled over every episode (against the best
single gait, pooled takes each P's own best):

    .venv/bin/python results/adaptors_compatible/screen_table.py results/adaptors_compatible/patch4
    .venv/bin/python results/adaptors_compatible/screen_table.py results/adaptors_compatible/patch4_v2 \\
        --paired --pairs joint_B_t17_shared:skin_B
"""
import argparse
import json
from pathlib import Path

from cobra_bringup.evaluation.patches import ORACLES, SWITCHES
from cobra_local_nav.learning.episodes import paired

p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
p.add_argument("folder", type=Path)
p.add_argument("--paired", action="store_true", help="each oracle and switch against the best single gait")
p.add_argument("--pairs", nargs="*", default=[], metavar="A:B", help="file stems: A - B, paired")
args = p.parse_args()
runs = {}
for f in sorted(args.folder.glob("*.json")):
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
best = {t: max(singles, key=lambda n: singles[n][t]["mean"]) for t in terrains} if singles else {}
if "oracle" in runs and singles:
    print("| best single / oracle | " + " | ".join(
        f"{singles[best[t]][t]['mean'] / runs['oracle'][1][t]['mean']:.2f} ({best[t]})" for t in terrains) + " | |")


def difference(a: str, b: dict) -> str:
    """runs[a] - b per terrain (b: terrain -> run name), paired, then over every episode of every
    terrain (pooled)."""
    cells, mine, theirs = [], [], []
    for t in terrains:
        x, y = runs[a][1][t]["returns"], runs[b[t]][1][t]["returns"]
        mine, theirs = mine + list(x), theirs + list(y)
        for d in (paired(x, y),) if t != terrains[-1] else (paired(x, y), paired(mine, theirs)):
            cells.append(f"{d['diff']:+.1f} ± {d['sem']:.1f} (z {d['z']:.1f})")
    return " | ".join(cells)


rows = []
if args.paired and singles:
    rows += [(f"{n} - best single", difference(n, best)) for n, (m, _, _) in runs.items() if n not in singles]
for pair in args.pairs:
    a, b = pair.split(":")
    rows.append((f"{a} - {b}", difference(a, {t: b for t in terrains})))
if rows:
    print("\n| paired difference | " + " | ".join(terrains) + " | pooled |")
    print("|---|" + "---|" * (len(terrains) + 1))
    for name, cells in rows:
        print(f"| {name} | {cells} |")
