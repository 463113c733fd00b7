"""Two policies on the same episodes, from evaluate.py touch --json or mixing --json files (either
kind for A and for B): A - B as they are, a P and pooled over every P (paired, ± standard error,
z), and A / B pooled:

    .venv/bin/python results/adaptors_patch4/pair_touch.py A.json:METHOD B.json:METHOD

A mixing file written before session 35 has no "episodes": they are rebuilt from its seeds as
evaluate.py ran them (episodes.episode_pairs).
"""
import json
import sys
from pathlib import Path

from cobra_local_nav.learning.episodes import episode_pairs, paired


def load(spec: str):
    """({P: {"as_is": returns in episode order}}, the episodes) of METHOD in a touch or mixing file."""
    path, method = spec.rsplit(":", 1)
    data = json.loads(Path(path).read_text())
    if "touch" in data:
        return data["touch"][method], data["episodes"]
    cells = data["mixing"][method]
    n = {c["n"] for c in cells.values()}.pop()
    episodes = data.get("episodes") or episode_pairs(data["seeds"][0], n, tuple(data["terrain_seeds"]))
    return {t: {"as_is": c["returns"]} for t, c in cells.items()}, [list(e) for e in episodes]


(a, eps_a), (b, eps_b) = (load(s) for s in sys.argv[1:3])
if eps_a != eps_b or sorted(a) != sorted(b):
    raise SystemExit("the files ran different episodes or terrains: no paired comparison")
print("| terrain | A | B | A - B | z | A / B |")
print("|---|---|---|---|---|---|")
pool_a, pool_b = [], []
for t in sorted(a):
    x, y = a[t]["as_is"], b[t]["as_is"]
    pool_a, pool_b = pool_a + x, pool_b + y
    d = paired(x, y)
    print(f"| {t} | {sum(x) / len(x):.1f} | {sum(y) / len(y):.1f} | {d['diff']:+.1f} ± {d['sem']:.1f} | {d['z']:.1f} "
          f"| {sum(x) / sum(y):.2f} |")
d = paired(pool_a, pool_b)
print(f"| pooled ({len(pool_a)}) | {sum(pool_a) / len(pool_a):.1f} | {sum(pool_b) / len(pool_b):.1f} "
      f"| {d['diff']:+.1f} ± {d['sem']:.1f} | {d['z']:.1f} | {sum(pool_a) / sum(pool_b):.2f} |")
