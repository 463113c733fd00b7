"""The teacher, the tilt switch (cobra_local_nav.learning.oracle.TILT_SWITCH), on the 40 held-out
episodes of each P of draft 2 that a premise file ran (the same (field, reset seed) pairs), so
that its clones compare with it episode by episode. Writes teacher_40.json here (from
premise_40.json), or OUT from PREMISE:

    COBRA_WORLDS=results/terrain_design/patchwork/worlds_draft.yaml .venv/bin/python \
        results/adaptors_tilt_clone/teacher_40.py [PREMISE OUT]
"""
import json
import multiprocessing as mp
import sys
from pathlib import Path

from cobra_bringup.evaluation.patches import patch_cell
from cobra_local_nav.learning.episodes import summary

HERE = Path(__file__).parent
PREMISE = Path(sys.argv[1]) if len(sys.argv) > 2 else HERE.parent / "terrain_design/patchwork/premise_40.json"
OUT = Path(sys.argv[2]) if len(sys.argv) > 2 else HERE / "teacher_40.json"
premise = json.loads(PREMISE.read_text())
seeds = [tuple(e) for e in premise["episodes"]]
jobs = [("tilt_switch", t, seeds, tuple(premise["library"])) for t in sorted(premise["returns"]["oracle"])]
if __name__ == "__main__":
    with mp.get_context("spawn").Pool(2) as pool:
        cells = pool.map(patch_cell, jobs)
    out = {"returns": {"tilt_switch": {t: summary(r) for _, t, r in cells}}, "episodes": premise["episodes"],
           "library": premise["library"]}
    OUT.write_text(json.dumps(out, indent=1))
    for _, t, r in cells:
        print(t, round(summary(r)["mean"], 1))
