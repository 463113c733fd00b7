"""The premise on cave floors with patches, from `evaluate.py caves --json` runs (one or more
FILEs, each run a (cave, method); a cave runs every method, so that the comparisons are paired
cave by cave). A run that does not arrive counts at the time limit (censored: the mean times
are then lower bounds for that method).

The premise (issue 18): the best single gait of the library (the lowest mean time) takes at
least 1.1x the per-patch oracle's time (``oracle``: the whole body on the gait of the patch
under its centre of mass; ``oracle_joint`` per joint), with the paired difference of the times
beyond 2 standard errors (cobra_local_nav.learning.episodes.paired). C6 comes from
`../adaptors_skin_switch/caves_table.py` over the same files.

    .venv/bin/python results/cave_patches/premise.py FILE [FILE ...] [--library G1,G2,...]
"""
import argparse
import json
from pathlib import Path

import numpy as np

from cobra_local_nav.learning.episodes import paired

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


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("files", nargs="+")
    p.add_argument("--library", default=LIBRARY)
    args = p.parse_args()
    runs, limit = load(args.files)
    library = [g for g in args.library.split(",") if g in runs]
    caves = sorted(set.intersection(*(set(r) for r in runs.values())))
    if "oracle" not in runs or not library or len(caves) < 2:
        raise SystemExit("need the oracle's and library gaits' runs on the same two caves or more")
    oracle = times(runs, "oracle", caves, limit)
    print(f"{len(caves)} caves ({caves[0]}..{caves[-1]}), every method on each; a failed run counts {limit:.0f} s\n")
    print("| method | arrives | mean time (s) | time / oracle's, per cave | - oracle |")
    print("|---|---|---|---|---|")
    for m in [m for m in ORACLES if m in runs] + [m for m in runs if m not in ORACLES]:
        t = times(runs, m, caves, limit)
        r = t / oracle
        rest = " | " if m == "oracle" else (f" {r.mean():.2f} ± {r.std(ddof=1) / np.sqrt(len(r)):.2f} | "
                                             + "{diff:+.0f} ± {sem:.0f} s (z {z:.1f})".format(**paired(t, oracle)))
        print(f"| {m} | {sum(runs[m][c]['success'] for c in caves)} of {len(caves)} | {t.mean():.0f} |{rest} |")
    best = min(library, key=lambda g: times(runs, g, caves, limit).mean())
    lead = paired(times(runs, best, caves, limit), oracle)
    holds = lead["ratio"] >= 1.1 and lead["z"] >= 2
    print(f"\npremise: best single gait {best} takes {lead['ratio']:.2f}x the oracle's time "
          f"({oracle.mean():.0f} s), paired {lead['diff']:+.0f} ± {lead['sem']:.0f} s (z {lead['z']:.1f}): "
          f"{'holds' if holds else 'does not hold'} (1.1x and 2 standard errors)")


if __name__ == "__main__":
    main()
