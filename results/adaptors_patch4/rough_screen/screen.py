"""A third gait for the per-joint skin switch, screened (session 35): the switch of the shipped
decSAC's teacher (reach 1, sidewave_T3 where the links' force leans past 17 degrees, residual_T6
otherwise, one CPG phase) with wave_T5 where that tilt swings from step to step
(oracle.TiltSwitch rough / roughness_deg / roughness_smoothing), beside the switch without it on
T3 and T5. 40 held-out episodes a cell (fields 100000-100039, reset seeds 30000-30039: those of
../../adaptors_compatible/patch4_v2/, so that the P cells pair with its joint_B_t17_reach1.json):

    COBRA_WORLDS=results/adaptors_compatible/worlds_patch4.yaml .venv/bin/python \\
        results/adaptors_patch4/rough_screen/screen.py OUT.json ROUGHNESS_DEG ROUGHNESS_SMOOTHING [--processes N] \\
        [--rough GAIT] [--library G1,G2,..] TERRAIN ..

--rough: the third gait (default wave_T5), in --library (default the shipped decSAC's); a gait of
this folder's policies/ (not shipped) is linked beside the shipped ones for the run.
"""
import argparse
import json
import multiprocessing as mp
import os
import tempfile
from pathlib import Path

from cobra_bringup.evaluation.patches import patch_cell
from cobra_local_nav.learning.episodes import episode_pairs, summary
from cobra_local_nav.library import NEXT_LIBRARY, linked_policies

HERE = Path(__file__).resolve().parent
BASE = {"tilted": "sidewave_T3", "level": "residual_T6", "threshold_deg": 17.0, "smoothing": 0.5,
        "source": "skin_joint", "reach": 1}

p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
p.add_argument("out", type=Path)
p.add_argument("roughness_deg", type=float)
p.add_argument("roughness_smoothing", type=float)
p.add_argument("terrains", nargs="+")
p.add_argument("--processes", type=int, default=1)
p.add_argument("--rough", default="wave_T5")
p.add_argument("--library", type=lambda s: tuple(s.split(",")), default=tuple(NEXT_LIBRARY))
args = p.parse_args()
LIBRARY = args.library
ROUGH = {**BASE, "rough": args.rough, "roughness_deg": args.roughness_deg, "roughness_smoothing": args.roughness_smoothing}
seeds = episode_pairs(30000, 40, (100000, 100039))
jobs = [("skin_joint_switch", t, seeds, LIBRARY, {"phase": "shared"}, ROUGH) for t in args.terrains]
jobs += [("skin_joint_switch", t, seeds, LIBRARY, {"phase": "shared"}, BASE) for t in args.terrains if t.startswith("T")]

if __name__ == "__main__":
    out = {"rough": {}, "base": {}}
    with tempfile.TemporaryDirectory() as tmp:
        ours = {f.name: f for f in (HERE / "policies").iterdir() if f.is_dir()} if (HERE / "policies").is_dir() else {}
        linked_policies(Path(tmp), ours)
        os.environ["COBRA_POLICIES"] = tmp                    # the workers inherit it
        with mp.get_context("spawn").Pool(args.processes) as pool:
            for job, (_, t, r) in zip(jobs, pool.imap(patch_cell, jobs)):
                key = "rough" if "rough" in job[5] else "base"
                out[key][t] = summary(r)
                print(key, t, round(out[key][t]["mean"], 1), flush=True)
    args.out.write_text(json.dumps({"switch_rough": ROUGH, "switch_base": BASE, "episodes": [list(e) for e in seeds],
                                    "library": list(LIBRARY), "returns": out}, indent=1))
