"""Two runs of the same held-out episodes, terrain by terrain: each FILE:METHOD (a file with
``returns[METHOD][terrain]["returns"]`` and ``episodes``, e.g. switch_40.py's), the means and the
paired difference A - B ± its standard error, z = diff / SE, and a last row over every
episode of every P pooled:

    .venv/bin/python results/adaptors_skin_switch/paired_table.py A_FILE:METHOD B_FILE:METHOD
"""
import json
import sys
from pathlib import Path

from cobra_local_nav.learning.episodes import paired


def load(spec: str) -> tuple[str, dict, list]:
    path, method = spec.rsplit(":", 1)
    data = json.loads(Path(path).read_text())
    return f"{Path(path).stem}:{method}", data["returns"][method], data["episodes"]


(a_name, a, a_eps), (b_name, b, b_eps) = load(sys.argv[1]), load(sys.argv[2])
if a_eps != b_eps:
    raise SystemExit("the files ran different episodes: no paired comparison")
print(f"| P | {a_name} | {b_name} | A - B | z |")
print("|---|---|---|---|---|")
for t in sorted(set(a) & set(b)):
    d = paired(a[t]["returns"], b[t]["returns"])
    print(f"| {t} | {a[t]['mean']:.1f} | {b[t]['mean']:.1f} | {d['diff']:+.1f} ± {d['sem']:.1f} | {d['z']:.1f} |")
both = sorted(set(a) & set(b))
d = paired([x for t in both for x in a[t]["returns"]], [x for t in both for x in b[t]["returns"]])
mean = lambda runs: sum(sum(runs[t]["returns"]) for t in both) / sum(len(runs[t]["returns"]) for t in both)
print(f"| all ({d['n']}) | {mean(a):.1f} | {mean(b):.1f} | {d['diff']:+.1f} ± {d['sem']:.1f} | {d['z']:.1f} |")
