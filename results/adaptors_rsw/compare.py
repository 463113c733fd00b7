"""decSAC cloned over the library with residual_sidewave_T3 as M3, against decSAC cloned over the
shipped library (sidewave_T3 as M3), paired episode by episode on P1-P6 of worlds.yaml (held-out
fields 100000-100039). The files are `evaluate.py touch --methods adaptive --policy
adaptive=DIR/policy --terrains P1 P2 P3 P4 P5 P6 --episodes 40 --seeds S --workers 1 --json`
(README.md here). The shipped clone's P5 cells are `../adaptors_patch4/p5_040/`'s (P5 changed in
session 35); its other cells are `../adaptors_patch4/dec_reach1_B4/`'s. Last, the seed-0 clone
against its teacher, the per-joint skin switch over the same library on the same episodes
(`teacher/`: `results/adaptors_compatible/run_40.py skin_joint_switch`, commands in README.md).

    .venv/bin/python results/adaptors_rsw/compare.py
"""
import json
from pathlib import Path

import numpy as np

from cobra_local_nav.learning.episodes import paired

HERE = Path(__file__).resolve().parent
PATCH4 = HERE.parent / "adaptors_patch4"
SHIPPED = {30000: [PATCH4 / "dec_reach1_B4" / "touch_40.json", PATCH4 / "p5_040" / "adaptive_30000.json"],
           30040: [PATCH4 / "dec_reach1_B4" / "touch_seeds30040.json", PATCH4 / "p5_040" / "adaptive_30040.json"]}
# (label, clone over the new library, clone over the shipped one), each as {reset seed: [files]}:
# a later file's cells replace an earlier one's
PAIRS = [("seed 0 (the shipped clone's)", {s: [HERE / "dec_seed0" / f"touch_P_{s}.json"] for s in SHIPPED}, SHIPPED),
         ("seed 1", {30000: [HERE / "dec_seed1" / "touch_P_30000.json"]},
          {30000: [HERE / "dec_sidewave_seed1" / "touch_P_30000.json"]})]
# how far two clones over the same (shipped) library differ: seed 1 against the shipped seed 0
REPEAT = ({30000: [HERE / "dec_sidewave_seed1" / "touch_P_30000.json"]}, {30000: SHIPPED[30000]})


def cells(files: list, key: str = "as_is") -> tuple[dict, list]:
    """({P: returns}, episodes) over ``files``, one method each; the files of a set must share their episodes."""
    out, episodes = {}, None
    for path in files:
        data = json.loads(path.read_text())
        if episodes is not None and data["episodes"] != episodes:
            raise SystemExit(f"{path}: other episodes than {files[0]}")
        episodes = data["episodes"]
        (_, by_terrain), = data["touch"].items()
        out.update({t: list(c[key]) for t, c in by_terrain.items()})
    return out, episodes


def row(label: str, a, b) -> str:
    p = paired(a, b)
    return (f"| {label} | {np.mean(a):.1f} | {np.mean(b):.1f} | {p['diff']:+.1f} ± {p['sem']:.1f} | "
            f"{p['z']:.1f} | {p['ratio']:.2f} | {p['n']} |")


def table(header: str, pairs: list) -> None:
    print(header)
    print("|---|---|---|---|---|---|---|")
    for label, new, old in pairs:
        a_all, b_all = [], []
        for seeds in sorted(new):
            (a, ea), (b, eb) = cells(new[seeds]), cells(old[seeds])
            if ea != eb:
                raise SystemExit(f"{label}, reset seeds {seeds}: the two clones ran other episodes")
            for t in sorted(a):
                print(row(f"{label}, {t}, reset seeds {seeds}", a[t], b[t]))
                a_all += a[t]
                b_all += b[t]
        print(row(f"{label}, pooled", a_all, b_all))


def teacher() -> None:
    print("| P, reset seeds | the clone (seed 0) | its teacher, the skin switch | difference | z | ratio | episodes |")
    print("|---|---|---|---|---|---|---|")
    a_all, b_all = [], []
    for seeds in sorted(SHIPPED):
        clone, episodes = cells([HERE / "dec_seed0" / f"touch_P_{seeds}.json"])
        data = json.loads((HERE / "teacher" / f"switch_{seeds}.json").read_text())
        if [list(e) for e in data["episodes"]] != [list(e) for e in episodes]:
            raise SystemExit(f"teacher, reset seeds {seeds}: other episodes than the clone's")
        switch = {t: c["returns"] for t, c in data["returns"]["skin_joint_switch"].items()}
        for t in sorted(clone):
            print(row(f"{t}, {seeds}", clone[t], switch[t]))
            a_all += clone[t]
            b_all += switch[t]
    print(row("pooled", a_all, b_all))


def mean_touch_same() -> None:
    """Whether every clone, with touch replaced by its mean, scores the shipped clone's returns to the digit."""
    same = all(cells(new[seeds], "mean_touch")[0] == cells(SHIPPED[seeds], "mean_touch")[0]
               for _, new, _ in PAIRS + [("", *REPEAT)] for seeds in new)
    print(f"With mean touch every clone scores the shipped clone's returns, episode by episode: {same}")


def main() -> None:
    table("| clone seed, P | over the new library | over the shipped library | difference | z | ratio | episodes |", PAIRS)
    print()
    table("| P | seed 1 over the shipped library | the shipped clone (seed 0) | difference | z | ratio | episodes |",
          [("shipped library", *REPEAT)])
    print()
    teacher()
    print()
    mean_touch_same()


if __name__ == "__main__":
    main()
