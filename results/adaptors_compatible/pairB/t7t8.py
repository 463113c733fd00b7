"""The whole-skin switch over two pairs on held-out T7 and T8 (40 episodes a cell, fields
100000-100039, reset seeds 30000-30039): wave_T5/residual_T6 (sac's teacher) and
sidewave_T3/residual_T6. Run: .venv/bin/python results/adaptors_compatible/pairB/t7t8.py OUT.json"""
import json, sys, multiprocessing as mp
from cobra_bringup.evaluation.patches import patch_cell
from cobra_local_nav.learning.episodes import summary
LIB = ("residual_T1", "residual_T2", "sidewave_T3", "residual_T4", "wave_T5", "residual_T6")
seeds = [(100000 + k, 30000 + k) for k in range(40)]
pairs = {"A_waveT5_resT6": {"tilted": "wave_T5", "level": "residual_T6"},
         "B_sidewaveT3_resT6": {"tilted": "sidewave_T3", "level": "residual_T6"}}
jobs = [("skin_switch", t, seeds, LIB, {}, sw) for name, sw in pairs.items() for t in ("T7", "T8")]
if __name__ == "__main__":
    with mp.get_context("spawn").Pool(1) as pool:
        cells = pool.map(patch_cell, jobs)
    out = {}
    for (name, _), (_, t, r) in zip([(n, t) for n in pairs for t in ("T7", "T8")], cells):
        out.setdefault(name, {})[t] = summary(r)
        print(name, t, round(summary(r)["mean"], 1), flush=True)
    json.dump({"returns": out, "library": LIB, "seeds": [30000, 30039], "terrain_seeds": [100000, 100039]},
              open(sys.argv[1], "w"), indent=1)
