"""The residual over sidewave_T3 against sidewave_T3, paired episode by episode, from the
`evaluate.py --json` and `run_40.py` files in heldout/ (commands in this folder's README.md):

1. each its own policy, on held-out fields of T1-T8 (the actor selected at step 100000; T3's
   first 40 episodes also for the step-25000 actor);
2. inside the library, M3 swapped (the step-45000 actor, named rsw_T3 in its files): the
   per-patch oracles on T7, T8 (reset seeds 30000-30039) and P1, P3 (30040-30079);
3. as the tilted gait of decSAC's teacher, the per-joint skin switch (links j - 1 .. j + 2,
   17 degrees, residual_T6 on the level, one CPG phase) on P1-P6 (worlds_patch4.yaml, as every
   file it pairs with), pooled over the six P.
Lateral rolling's first 40 episodes on T3 are the report's cell (results/evaluation.json).

    .venv/bin/python results/residual_gaits/T3_over_sidewave/compare.py
"""
import json
from pathlib import Path

import numpy as np

from cobra_local_nav.learning.episodes import paired

HERE = Path(__file__).resolve().parent
DATA = HERE / "heldout"
RESULTS = HERE.parent.parent
HEADER = ["| {} | with the residual | with sidewave_T3 | difference | z | ratio | episodes |",
          "|---|---|---|---|---|---|---|"]


def returns(path: Path) -> dict:
    return json.loads(path.read_text())["returns"]


def row(label: str, a, b) -> str:
    p = paired(a, b)
    return (f"| {label} | {np.mean(a):.1f} | {np.mean(b):.1f} | {p['diff']:+.1f} ± {p['sem']:.1f} | "
            f"{p['z']:.1f} | {p['ratio']:.2f} | {p['n']} |")


def own_policies() -> None:
    print("1. Each its own policy, held-out fields (fields 100000-100039):\n")
    print("\n".join(HEADER).format("terrain (file)"))
    for path in sorted(DATA.glob("heldout_*.json")):
        cells = returns(path)
        for terrain in cells["M3"]:
            print(row(f"{terrain} ({path.stem})", cells["M3"][terrain]["returns"], cells["sidewave_T3"][terrain]["returns"]))
    first, second = (returns(DATA / f) for f in ("heldout_T1T8_step100000.json", "heldout_T3_step100000_seeds30040.json"))
    ours = first["M3"]["T3"]["returns"] + second["M3"]["T3"]["returns"]
    print(row("T3, both seed sets (step 100000)", ours,
              first["sidewave_T3"]["T3"]["returns"] + second["sidewave_T3"]["T3"]["returns"]))
    # lateral rolling, T3's best scripted gait, on the first set: the report's cell (the same episodes)
    report = json.loads((RESULTS / "evaluation.json").read_text())["generalization"]["returns"]
    rolling = report["scripted_lateral_rolling"]["T3"]["returns"] + second["scripted_lateral_rolling"]["T3"]["returns"]
    print(row("T3, both seed sets (step 100000), against lateral rolling", ours, rolling))


def inside_library() -> None:
    print("\n2. Inside the library, M3 swapped (step 45000), 40 episodes a terrain:\n")
    print("\n".join(HEADER).format("terrain, method"))
    for ours, theirs in [(DATA / "premise_T78_rsw.json", RESULTS / "terrain_design" / "t7t8_patchwork" / "premise_T78_30000.json"),
                         (DATA / "premise_P13_rsw_seeds30040.json", RESULTS / "adaptors_patch4" / "premise_seeds30040.json")]:
        a, b = returns(ours), returns(theirs)
        for terrain in a["oracle"]:
            for m, n in [("rsw_T3", "sidewave_T3"), ("oracle", "oracle"), ("oracle_joint", "oracle_joint")]:
                print(row(f"{terrain}, {m}", a[m][terrain]["returns"], b[n][terrain]["returns"]))


def switch_cells(path: Path) -> dict:
    return {t: c["returns"] for t, c in returns(path)["skin_joint_switch"].items()}


def teacher_switch() -> None:
    print("\n3. decSAC's teacher, the per-joint skin switch, with it as the tilted gait:\n")
    print("\n".join(HEADER).format("P (actor, reset seeds)"))
    before = {"30000": switch_cells(RESULTS / "adaptors_compatible" / "patch4_v2" / "joint_B_t17_reach1.json"),
              "30040": switch_cells(DATA / "joint_B_t17_reach1_sidewave_seeds30040.json")}
    runs = [("step 45000", "30000", "joint_B_t17_reach1_rsw45.json"),
            ("step 100000", "30000", "joint_B_t17_reach1_rsw100.json"),
            ("step 100000", "30040", "joint_B_t17_reach1_rsw100_seeds30040.json")]
    shipped = ([], [])                  # the shipped actor's episodes over both seed sets
    for actor, seeds, name in runs:
        ours = switch_cells(DATA / name)
        for terrain in sorted(ours):
            print(row(f"{terrain} ({actor}, {seeds})", ours[terrain], before[seeds][terrain]))
        a = [r for t in sorted(ours) for r in ours[t]]
        b = [r for t in sorted(ours) for r in before[seeds][t]]
        print(row(f"pooled ({actor}, {seeds})", a, b))
        if actor == "step 100000":
            shipped[0].extend(a)
            shipped[1].extend(b)
    print(row("pooled over both seed sets (step 100000)", *shipped))

if __name__ == "__main__":
    own_policies()
    inside_library()
    teacher_switch()
