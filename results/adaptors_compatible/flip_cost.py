"""What scattered errors cost two switches, and whether the costs differ: for each pair of files
(switch with errors put in, the same switch without), the pooled cost over every episode of
every P, and the paired difference of the two costs (episode by episode: the files run the same
episodes):

    .venv/bin/python results/adaptors_compatible/flip_cost.py FLIP_A:METHOD SWITCH_A:METHOD FLIP_B:METHOD SWITCH_B:METHOD
"""
import json
import sys
from pathlib import Path

from cobra_local_nav.learning.episodes import paired


def pooled(spec: str) -> tuple[list, list]:
    path, method = spec.rsplit(":", 1)
    data = json.loads(Path(path).read_text())
    runs = data["returns"][method]
    return [x for t in sorted(runs) for x in runs[t]["returns"]], data["episodes"]


files = [pooled(s) for s in sys.argv[1:5]]
if any(eps != files[0][1] for _, eps in files):
    raise SystemExit("the files ran different episodes: no paired comparison")
(fa, _), (sa, _), (fb, _), (sb, _) = files
for name, f, s in (("A", fa, sa), ("B", fb, sb)):
    d = paired(f, s)
    print(f"cost of the errors, {name}: {d['diff']:+.1f} ± {d['sem']:.1f} (z {d['z']:.1f}, {d['n']} episodes)")
d = paired([x - y for x, y in zip(fa, sa)], [x - y for x, y in zip(fb, sb)])
print(f"A's cost - B's cost: {d['diff']:+.1f} ± {d['sem']:.1f} (z {d['z']:.1f})")
