"""The premise and C6 on cave floors with patches, from `evaluate.py caves --json` runs (one or
more FILEs, each run a (cave, method); a cave runs every method, so that the comparisons are
paired cave by cave). A run that does not arrive counts at the time limit (censored: the
mean times are then lower bounds for that method).

1. The premise (issue 18): the best single gait of the library (the lowest mean time) takes at
   least 1.1x the per-patch oracle's time (``oracle``: the whole body on the gait of the patch
   under its centre of mass; ``oracle_joint`` per joint), with the paired difference of the
   times beyond 2 standard errors.
2. Every method's arrivals and mean time, and its time over the oracle's, cave by cave.
3. C6: a method arrives in every cave in at most 0.9x the time of the best other method that
   arrived there (the oracles are no methods: they read the world).

    .venv/bin/python results/cave_patches/premise.py FILE [FILE ...] [--library G1,G2,...]
"""
import argparse
import json
from pathlib import Path

import warnings

import numpy as np

warnings.simplefilter("ignore", RuntimeWarning)      # one cave: no standard error (nan)

LIBRARY = "residual_T1,residual_T2,sidewave_T3,residual_T4,wave_T5,residual_T6"
ORACLES = ("oracle", "oracle_joint")


def load(files) -> tuple[dict, float]:
    """({method: {cave: run}}, the time limit) of the files' runs (the same limit in all)."""
    runs, limits = {}, set()
    for f in files:
        data = json.loads(Path(f).read_text())
        limits.add(float(data["time_limit_s"]))
        for r in data["runs"]:
            runs.setdefault(r["method"], {})[r["cave_seed"]] = r
    if len(limits) != 1:
        raise SystemExit(f"the files ran different time limits: {sorted(limits)}")
    return runs, limits.pop()


def times(runs: dict, method: str, caves, limit: float) -> np.ndarray:
    return np.array([runs[method][c]["time_s"] if runs[method][c]["success"] else limit for c in caves])


def paired(a: np.ndarray, b: np.ndarray) -> str:
    d = a - b
    se = d.std(ddof=1) / np.sqrt(len(d)) if len(d) > 1 else float("nan")
    return f"{d.mean():+.0f} ± {se:.0f} s (z {d.mean() / se:.1f})" if se > 0 else f"{d.mean():+.0f} s"


def ratio(a: np.ndarray, b: np.ndarray) -> str:
    r = a / b
    se = r.std(ddof=1) / np.sqrt(len(r)) if len(r) > 1 else float("nan")
    return f"{r.mean():.2f} ± {se:.2f}"


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("files", nargs="+")
    p.add_argument("--library", default=LIBRARY)
    args = p.parse_args()
    runs, limit = load(args.files)
    library = [g for g in args.library.split(",") if g in runs]
    methods = [m for m in runs if m not in ORACLES]
    caves = sorted(set.intersection(*(set(r) for r in runs.values())))
    if "oracle" not in runs or not library or not caves:
        raise SystemExit("need the oracle's runs and library gaits' runs on the same caves")
    oracle = times(runs, "oracle", caves, limit)
    print(f"{len(caves)} caves ({caves[0]}..{caves[-1]}), every method on each; a failed run counts {limit:.0f} s\n")
    print("| method | arrives | mean time (s) | time / oracle's, per cave | - oracle |")
    print("|---|---|---|---|---|")
    for m in [*ORACLES, *methods]:
        if m not in runs:
            continue
        t = times(runs, m, caves, limit)
        arrived = sum(runs[m][c]["success"] for c in caves)
        rest = " | " if m == "oracle" else f" {ratio(t, oracle)} | {paired(t, oracle)}"
        print(f"| {m} | {arrived} of {len(caves)} | {t.mean():.0f} |{rest} |")
    best = min(library, key=lambda g: times(runs, g, caves, limit).mean())
    t_best = times(runs, best, caves, limit)
    lead = t_best - oracle
    se = lead.std(ddof=1) / np.sqrt(len(lead))
    holds = t_best.mean() >= 1.1 * oracle.mean() and lead.mean() >= 2 * se
    print(f"\npremise: best single gait {best} ({t_best.mean():.0f} s) takes {t_best.mean() / oracle.mean():.2f}x "
          f"the oracle's time ({oracle.mean():.0f} s), paired {paired(t_best, oracle)}: "
          f"{'holds' if holds else 'does not hold'} (1.1x and 2 standard errors)")
    print("\nC6 (every cave in at most 0.9x the best other method's time; the oracles are no methods):")
    for m in ("adaptive", "sac"):
        if m not in runs:
            continue
        r = []
        for c in caves:
            others = [runs[o][c]["time_s"] for o in methods if o != m and runs[o][c]["success"]]
            if runs[m][c]["success"] and others:
                r.append(runs[m][c]["time_s"] / min(others))
        arrived = sum(runs[m][c]["success"] for c in caves)
        r = np.array(r)
        print(f"- {m}: arrives in {arrived} of {len(caves)}; / best other {r.mean():.2f} ± "
              f"{r.std(ddof=1) / np.sqrt(len(r)) if len(r) > 1 else float('nan'):.2f} over {len(r)} caves, "
              f"at most 0.9x in {int((r <= 0.9).sum())}: C6 {'holds' if arrived == len(caves) and (r <= 0.9).all() else 'does not hold'}")


if __name__ == "__main__":
    main()
