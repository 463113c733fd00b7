"""P5 redesigned (session 35): the premise on P5 at descent_fraction 0.5 (worlds_p5_050.yaml) and
0.4 (worlds.yaml since session 35; 0.6 before), and the shipped Adaptors on the new P5, at 80 paired
held-out episodes (fields 100000-100039, reset seeds 30000-30079 in two sets of 40).

Made by, for F in 050 (COBRA_WORLDS=results/adaptors_patch4/p5_040/worlds_p5_050.yaml) and 040
(worlds.yaml) and S in 30000 30040:

    python3 scripts/evaluate.py patches --terrains P5 --episodes 40 --seeds S --workers 1 --json > premise_F_S.json
    python3 scripts/evaluate.py touch --methods adaptive --terrains P5 --episodes 40 --seeds S --workers 1 --json > adaptive_S.json

(the same with sac), each 4-5 min on one core. Then:

    .venv/bin/python results/adaptors_patch4/p5_040/p5.py
"""
import json
import sys
from pathlib import Path

from cobra_bringup.evaluation.patches import premise_table
from cobra_local_nav.learning.episodes import summary

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent))
from summary80 import table  # noqa: E402


def pooled(fraction: str) -> tuple[dict, list, list]:
    """({method: {'P5': summary}} over both sets of premise_FRACTION_*.json, the library, the episodes)."""
    a, b = (json.loads((HERE / f"premise_{fraction}_{s}.json").read_text()) for s in (30000, 30040))
    if a["library"] != b["library"]:
        raise SystemExit(f"{fraction}: the two sets ran different libraries")
    cells = {m: {t: summary(list(a["returns"][m][t]["returns"]) + list(b["returns"][m][t]["returns"]))
                 for t in a["returns"][m]} for m in a["returns"]}
    return cells, a["library"], a["episodes"] + b["episodes"]


if __name__ == "__main__":
    for fraction, label in (("050", "descent_fraction 0.5"), ("040", "descent_fraction 0.4 (worlds.yaml)")):
        cells, library, _ = pooled(fraction)
        print(f"P5 at {label}, 80 episodes:\n" + premise_table(cells, library, ["P5"]) + "\n")
    cells, library, episodes = pooled("040")
    for method in ("adaptive", "sac"):
        first, second = (json.loads((HERE / f"{method}_{s}.json").read_text()) for s in (30000, 30040))
        print(f"{method} on the new P5:\n" + table(first, second, method, cells, library, episodes) + "\n")
