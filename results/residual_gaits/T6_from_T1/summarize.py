#!/usr/bin/env python3
"""The paired tables of README.md: the run's 20k actor (the shipped residual_T6) on the 80
held-out T6 episodes of results/wave_search/heldout_T6_80.json, against steered tumbling (T6's
best scripted gait), the CMA-ES wave, the wave's residual (T6_wave_nophase's 30k actor, the
residual_T6 shipped before) and residual_T1 (where the run started). Run:
.venv/bin/python results/residual_gaits/T6_from_T1/summarize.py"""

import json
from pathlib import Path

from cobra_local_nav.learning.episodes import paired

HERE = Path(__file__).resolve().parent


def returns(path, method):
    data = json.loads(Path(path).read_text())
    return data["episodes"], data["returns"][method]["T6"]["returns"]


episodes, actor = returns(HERE / "heldout_T6_20k_actor.json", "M6")
others = {"steered tumbling": returns(HERE.parents[1] / "wave_search" / "heldout_T6_80.json", "scripted_tumbling"),
          "the CMA-ES wave": returns(HERE.parents[1] / "wave_search" / "heldout_T6_80.json", "cma_T6"),
          "the wave's residual (30k)": returns(HERE.parent / "T6_wave_nophase" / "heldout_T6_30k.json", "M6"),
          "residual_T1": returns(HERE / "heldout_T6_residual_T1.json", "residual_T1")}
assert all(e == episodes for e, _ in others.values()), "not the same episodes"
print(f"the 20k actor: {sum(actor) / 80:.1f} on 80 episodes, {sum(actor[:40]) / 40:.1f} on the first 40")
for label, (_, r) in others.items():
    print(f"{label}: {sum(r) / 80:.1f} on 80, {sum(r[:40]) / 40:.1f} on the first 40")
    for n, start in ((40, 0), (80, 40), (80, 0)):
        d = paired(actor[start:n], r[start:n])
        which = f"episodes {start + 1}-{n}" if start else f"{n} episodes"
        print(f"  the 20k actor against it ({which}): ratio {d['ratio']:.2f}, {d['diff']:+.1f} ± {d['sem']:.1f} "
              f"(z {d['z']:.2f})")
