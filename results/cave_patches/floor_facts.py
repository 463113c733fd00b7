"""Two facts behind the cave patches' design (README.md here), from committed files and code:

1. the direction of the A* plans of the report's caves 0-4 (`results/caves/<method>_cave<k>.json`,
   the first plan of each run): the share of each plan's length that steps toward -x and -y;
2. the planner's mean cost of the free cells of each patch kind on a cave floor (with
   COBRA_WORLDS naming a draft with `cave.patches`; cave 0's /map, cobra_sim.traversability).

    .venv/bin/python results/cave_patches/floor_facts.py
    COBRA_WORLDS=results/cave_patches/worlds_draft1.yaml .venv/bin/python results/cave_patches/floor_facts.py
"""
import json
from pathlib import Path

import numpy as np

from cobra_sim.worlds import FREE, make_cave

CAVES = Path(__file__).resolve().parents[1] / "caves"

for k in range(5):
    plan = np.array(json.loads((CAVES / f"residual_T1_cave{k}.json").read_text())["plan"])
    step = np.diff(plan, axis=0)
    length = np.hypot(*step.T)
    print(f"cave {k}: plan {length.sum():.0f} m, toward -x {length[step[:, 0] < 0].sum() / length.sum():.2f}, "
          f"toward -y {length[step[:, 1] < 0].sum() / length.sum():.2f}")
world = make_cave(0)
if world.patches is not None:
    grid = world.traversability_grid()
    cost = np.asarray(grid["data"]).reshape(grid["height"], grid["width"])
    res, (x0, y0) = grid["resolution"], grid["origin"]
    rows, cols = np.mgrid[0:grid["height"], 0:grid["width"]]
    xs, ys = x0 + (cols + 0.5) * res, y0 + (rows + 0.5) * res
    kind = np.vectorize(world.patches.kind_at)(xs, ys)
    free = world.blocks[(ys // world.block).astype(int), (xs // world.block).astype(int)] == FREE
    for k in world.patches.kinds:
        cells = free & (kind == k) & (cost < 100)
        print(f"cave 0, {k} patches: mean cost {cost[cells].mean():.1f} over {cells.sum()} free cells")
