#!/usr/bin/env python3
"""The paired tables of README.md: the 10k and 30k actors on the 80 held-out T6 episodes of
results/wave_search/heldout_T6_80.json (steered tumbling, the CMA-ES wave), and the other
shipped gaits on the first 40 (heldout_T6_diagonal.json). Run:
.venv/bin/python results/residual_gaits/T6_wave_nophase/summarize.py"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent
from cobra_local_nav.learning.episodes import paired


def returns(path, method):
    data = json.loads(Path(path).read_text())
    return data["episodes"], data["returns"][method]["T6"]["returns"]


episodes, tumbling = returns(HERE.parents[1] / "wave_search" / "heldout_T6_80.json", "scripted_tumbling")
_, wave = returns(HERE.parents[1] / "wave_search" / "heldout_T6_80.json", "cma_T6")
actors = {k: returns(HERE / f"heldout_T6_{k}.json", "M6") for k in ("10k", "30k")}
assert all(e == episodes for e, _ in actors.values()), "not the same episodes"
diag_eps, _ = returns(HERE / "heldout_T6_diagonal.json", "residual_T6")
assert diag_eps == episodes[:40], "the diagonal's episodes are not the first 40"


def line(label, a, b, n, start=0):
    d = paired(a[start:n], b[start:n])
    which = f"episodes {start + 1}-{n}" if start else f"{n} episodes"
    print(f"  {label} ({which}): ratio {d['ratio']:.2f}, {d['diff']:+.1f} ± {d['sem']:.1f} (z {d['z']:.2f})")


for k, (_, r) in actors.items():
    print(f"the {k} actor: {sum(r) / len(r):.1f} on 80, {sum(r[:40]) / 40:.1f} on the first 40")
    for n, start in ((40, 0), (80, 40), (80, 0)):
        line("against steered tumbling", r, tumbling, n, start)
        line("against the CMA-ES wave", r, wave, n, start)
line("the 30k actor against the 10k actor", actors["30k"][1], actors["10k"][1], 80)
diag = json.loads((HERE / "heldout_T6_diagonal.json").read_text())["returns"]
for m in diag:
    if m != "residual_T6":
        r = diag[m]["T6"]["returns"]
        print(f"{m}: {sum(r) / 40:.1f} on the first 40")
        line(f"the 10k actor against {m}", actors["10k"][1], r, 40)
        line(f"the 30k actor against {m}", actors["30k"][1], r, 40)
line("residual_T1 against steered tumbling", diag["residual_T1"]["T6"]["returns"], tumbling, 40)
