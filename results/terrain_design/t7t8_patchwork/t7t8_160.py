"""T7 and T8 at 160 paired held-out episodes (session 39): t7t8.py's 80 (reset seeds 30000-30079)
and a replication of 80 more (30080-30159) on the same fields 100000-100039. The new files, for
S in 30080 and 30120 (`/root/cobra-runs/s39/t78.sh`, 35 min on one core beside another run):

    python3 scripts/evaluate.py generalization --methods adaptive sac dr residual_T1 residual_T2 sidewave_T3 \\
        residual_T4 wave_T5 residual_T6 --terrains T7 T8 --episodes 40 --seeds S --workers 1 --json > gen_T78_S.json
    python3 scripts/evaluate.py patches --terrains T7 T8 --episodes 40 --seeds S --workers 1 --json > premise_T78_S.json
    python3 scripts/evaluate.py touch --methods adaptive sac --terrains T7 T8 --episodes 40 --seeds S --workers 1 --json > touch_T78_S.json

Then `.venv/bin/python results/terrain_design/t7t8_patchwork/t7t8_160.py` prints C2 as Table 1
runs it, the premise and the Adaptors' touch tables, for the replication alone and for the 160.
"""
import json
import sys
from pathlib import Path

from cobra_bringup.evaluation.patches import premise_table
from cobra_local_nav.learning.episodes import summary

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parents[1] / "adaptors_patch4"))
from summary80 import table  # noqa: E402
from t7t8 import c2_table  # noqa: E402

T = ("T7", "T8")
NEW, BEFORE = (30080, 30120), (30000, 30040)


def load(name: str) -> dict:
    return json.loads((HERE / name).read_text())


def pooled(sets: list[dict]) -> dict:
    """{method: {terrain: summary}} over ``sets`` (evaluate.py --json files), episode by episode."""
    return {m: {t: summary([r for s in sets for r in s["returns"][m][t]["returns"]]) for t in T} for m in sets[0]["returns"]}


def merged_touch(sets: list[dict]) -> dict:
    return {"episodes": [e for s in sets for e in s["episodes"]],
            "touch": {m: {t: {k: [v for s in sets for v in s["touch"][m][t][k]] for k in ("as_is", "mean_touch")}
                          for t in T} for m in sets[0]["touch"]}}


def report(seeds: tuple) -> str:
    premise = [load(f"premise_T78_{s}.json") for s in seeds]
    gen = [load(f"gen_T78_{s}.json") for s in seeds]
    touch = [load(f"touch_T78_{s}.json") for s in seeds]
    library = premise[0]["library"]
    episodes = [e for p in premise for e in p["episodes"]]
    for files in (gen, touch):
        if [e for f in files for e in f["episodes"]] != episodes:
            raise SystemExit("the files ran other episodes than the premise's")
    cells, table1 = pooled(premise), pooled(gen)
    out = [f"premise, {len(episodes)} episodes:\n" + premise_table(cells, library, list(T)),
           f"\nC2 as Table 1 runs it (each gait its own policy), {len(episodes)} episodes:\n" + c2_table(table1, library)]
    half = len(seeds) // 2
    for m in ("adaptive", "sac"):
        out.append(f"\n{m} against the library inside the Adaptors' env, {len(episodes)} episodes:\n"
                   + table(merged_touch(touch[:half]), merged_touch(touch[half:]), m, cells, library, episodes))
    return "\n".join(out)


if __name__ == "__main__":
    runs = [(NEW, "the replication alone (reset seeds 30080-30159)"), (BEFORE + NEW, "pooled (30000-30159)")]
    if "--before" in sys.argv:
        runs = [(BEFORE, "before (30000-30079), as t7t8.txt")]
    for seeds, what in runs:
        print(f"## T7 and T8, {what}\n\n{report(seeds)}\n")
