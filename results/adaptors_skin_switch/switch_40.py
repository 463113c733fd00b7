"""A scripted switch of cobra_bringup.evaluation.patches.SWITCHES (tilt_switch, skin_switch) on the
held-out episodes of each P of draft 2 that a premise file ran (the same (field, reset seed)
pairs), so that it and the clones compare episode by episode. Writes OUT (JSON):

    COBRA_WORLDS=results/terrain_design/patchwork/worlds_draft.yaml .venv/bin/python \\
        results/adaptors_skin_switch/switch_40.py METHOD PREMISE OUT [PROCESSES [PHASE [SWITCH_JSON]]]

PHASE: the CPG bank's (CobraAdaptive-v0 ``phase``: independent, the default, or shared);
SWITCH_JSON: the switch's kwargs changed from its spec, e.g. '{"hysteresis_deg": 4.0}'.
"""
import json
import multiprocessing as mp
import sys
from pathlib import Path

from cobra_bringup.evaluation.patches import patch_cell
from cobra_local_nav.learning.episodes import summary

method, premise_path, out_path = sys.argv[1], Path(sys.argv[2]), Path(sys.argv[3])
processes = int(sys.argv[4]) if len(sys.argv) > 4 else 2
phase = sys.argv[5] if len(sys.argv) > 5 else "independent"
changed = json.loads(sys.argv[6]) if len(sys.argv) > 6 else {}
premise = json.loads(premise_path.read_text())
seeds = [tuple(e) for e in premise["episodes"]]
jobs = [(method, t, seeds, tuple(premise["library"]), {"phase": phase}, changed)
        for t in sorted(premise["returns"]["oracle"])]
if __name__ == "__main__":
    with mp.get_context("spawn").Pool(processes) as pool:
        cells = pool.map(patch_cell, jobs)
    out_path.write_text(json.dumps({"returns": {method: {t: summary(r) for _, t, r in cells}}, "phase": phase,
                                    "switch_changed": changed, "episodes": premise["episodes"], "library": premise["library"]}, indent=1))
    for _, t, r in cells:
        print(t, round(summary(r)["mean"], 1))
