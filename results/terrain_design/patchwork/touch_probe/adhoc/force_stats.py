"""The summed skin force per frame, on steps collected by collect.py (oracle drive):
    .venv/bin/python results/terrain_design/patchwork/touch_probe/adhoc/force_stats.py train12k.npz"""
import sys

import numpy as np

d = np.load(sys.argv[1])
tax = d["obs"][:, 21:].reshape(-1, 10, 207)
j = d["joint"]
descent, level = np.isin(j, [2, 4]).all(1), (~np.isin(j, [2, 4])).all(1)
for name, m in (("all joints on a descent", descent), ("all joints on level ground", level)):
    print(name, int(m.sum()), "steps: summed force %.1f N, its std over frames %.1f N" % (tax[m].sum(-1).mean(), tax[m].sum(-1).std()))
