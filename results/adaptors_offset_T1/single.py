#!/usr/bin/env python3
"""One library gait alone on P1-P6, in CobraAdaptive-v0 over this trial's library (every joint
on it: cobra_bringup.evaluation.patches.patch_cell), on the 40 held-out episodes a P that the
Adaptors' touch_40.json files use (fields 100000-100039, reset seeds 30000-30039). Writes
single_40.json here. Run: .venv/bin/python results/adaptors_offset_T1/single.py [GAIT]"""
import json
import sys
from pathlib import Path

from cobra_bringup.evaluation.patches import patch_cell
from cobra_bringup.evaluation.pool import by_cell, episodes_json, run_jobs
from cobra_local_nav.learning.episodes import episode_pairs, summary

HERE = Path(__file__).resolve().parent
LIBRARY = ["residual_T6_offset_T1", "residual_T2", "sidewave_T3", "residual_T4", "wave_T5", "residual_T6"]

if __name__ == "__main__":
    gait = sys.argv[1] if len(sys.argv) > 1 else LIBRARY[0]
    seeds = episode_pairs(30000, 40, (100000, 100039))
    jobs = [(gait, f"P{i}", seeds, LIBRARY) for i in range(1, 7)]
    outs = run_jobs(patch_cell, jobs, 2, lambda o: f"{o[0]} on {o[1]}: {sum(o[2]) / len(o[2]):.1f}")
    (HERE / "single_40.json").write_text(episodes_json("returns", by_cell(outs, summary), seeds, (100000, 100039),
                                                       library=LIBRARY))
