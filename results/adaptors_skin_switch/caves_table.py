"""C6 in caves 0-4: a method's evaluate.py caves --json runs against other methods' runs of the same
caves (each FILE:METHOD), cave by cave: arrival, sim time, path, and the time over the best other
method that arrived (C6 asks every cave, in at most 0.9x that time):

    .venv/bin/python results/adaptors_skin_switch/caves_table.py FILE:METHOD OTHER_FILE:OTHER_METHOD ...
"""
import json
import sys
from pathlib import Path


def runs(spec: str) -> tuple[str, dict]:
    path, method = spec.rsplit(":", 1)
    got = {r["cave_seed"]: r for r in json.loads(Path(path).read_text())["runs"] if r["method"] == method}
    if not got:
        raise SystemExit(f"{path}: no runs of {method}")
    return method, got


def cell(run: dict) -> str:
    return f"{run['time_s']:.0f} s, {run['path_m']:.0f} m" if run["success"] else f"no ({run.get('reason', 'failed')})"


(ours, mine), others = runs(sys.argv[1]), [runs(s) for s in sys.argv[2:]]
names = [m for m, _ in others]
print(f"| cave | {ours} | " + " | ".join(names) + " | / best other |")
print("|---" * (len(names) + 3) + "|")
for cave in sorted(mine):
    r = mine[cave]
    times = [o[cave]["time_s"] for _, o in others if cave in o and o[cave]["success"]]
    ratio = f"{r['time_s'] / min(times):.2f}" if r["success"] and times else "-"
    print(f"| {cave} | {cell(r)} | " + " | ".join(cell(o[cave]) if cave in o else "-" for _, o in others) + f" | {ratio} |")
