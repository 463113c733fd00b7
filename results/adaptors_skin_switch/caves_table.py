"""C6: a method's evaluate.py caves --json runs against other methods' runs of the same caves
(each FILE:METHOD), cave by cave: arrival, sim time, path, and the time over the best other
method that arrived (C6 asks every cave, in at most 0.9x that time); then each method's
arrivals, and over the caves where the method and some other arrived, the mean of that ratio
with its standard error and the caves at 0.9x or less:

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

ratios = []
for cave in sorted(mine):
    times = [o[cave]["time_s"] for _, o in others if cave in o and o[cave]["success"]]
    if mine[cave]["success"] and times:
        ratios.append(mine[cave]["time_s"] / min(times))
print()
for name, got in [(ours, mine)] + others:
    print(f"{name}: arrives in {sum(r['success'] for r in got.values())} of {len(got)} caves")
if ratios:
    r = sorted(ratios)
    se = (sum((x - sum(r) / len(r)) ** 2 for x in r) / (len(r) - 1)) ** 0.5 / len(r) ** 0.5 if len(r) > 1 else float("nan")
    print(f"{ours} / best other: mean {sum(r) / len(r):.2f} ± {se:.2f} over {len(r)} caves (median {r[len(r) // 2]:.2f}), "
          f"at most 0.9x in {sum(x <= 0.9 for x in r)}")
