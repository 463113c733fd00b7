"""The README's table of this run by bands of env steps: mean training return, selection return
(with how many selection evaluations), entropy per head and temperature, from progress.csv.

    .venv/bin/python results/adaptors_patch4/sac_dec_B4/bands.py
"""
import csv
from pathlib import Path

import numpy as np

BANDS = [(6000, 16000), (16000, 40000), (40000, 70000), (70000, 100000)]

rows = list(csv.DictReader((Path(__file__).resolve().parent / "progress.csv").open()))


def band(lo: int, hi: int, key: str) -> list[float]:
    """The logged values of ``key`` for lo < env_steps <= hi (NaN: not logged at that step)."""
    values = (float(r[key]) for r in rows if lo < int(r["env_steps"]) <= hi)
    return [v for v in values if not np.isnan(v)]


print("| steps | training return | selection return | entropy per head (nats) | temperature |\n|---|---|---|---|---|")
for lo, hi in BANDS:
    sel = band(lo, hi, "eval_return")
    print(f"| {lo}-{hi} | {np.mean(band(lo, hi, 'return_mean')):.1f} | {np.mean(sel):.1f} ({len(sel)}) | "
          f"{np.mean(band(lo, hi, 'entropy')):.2f} | {np.mean(band(lo, hi, 'alpha')):.4f} |")
