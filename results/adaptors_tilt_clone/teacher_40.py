"""The teacher, the tilt switch (cobra_local_nav.learning.oracle.TILT_SWITCH), on the 40 held-out
episodes of each P of draft 2 that premise_40.json ran (the same (field, reset seed) pairs), so
that its clones compare with it episode by episode. Writes teacher_40.json here:

    COBRA_WORLDS=results/terrain_design/patchwork/worlds_draft.yaml .venv/bin/python \
        results/adaptors_tilt_clone/teacher_40.py
"""
import json
import multiprocessing as mp
from pathlib import Path

from cobra_bringup.evaluation.patches import patch_cell
from cobra_local_nav.learning.episodes import summary

HERE = Path(__file__).parent
premise = json.loads((HERE.parent / "terrain_design/patchwork/premise_40.json").read_text())
seeds = [tuple(e) for e in premise["episodes"]]
jobs = [("tilt_switch", t, seeds, tuple(premise["library"])) for t in sorted(premise["returns"]["oracle"])]
if __name__ == "__main__":
    with mp.get_context("spawn").Pool(2) as pool:
        cells = pool.map(patch_cell, jobs)
    out = {"returns": {"tilt_switch": {t: summary(r) for _, t, r in cells}}, "episodes": premise["episodes"],
           "library": premise["library"]}
    (HERE / "teacher_40.json").write_text(json.dumps(out, indent=1))
    for _, t, r in cells:
        print(t, round(summary(r)["mean"], 1))
