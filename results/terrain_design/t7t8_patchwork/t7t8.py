"""T7 and T8 redesigned as held-out patchworks (session 36): the premise (no single gait of the
library within 10 % of the per-patch oracle) on four drafts, on diagnostic fields, and then on
the chosen T7 and T8 at 80 paired held-out episodes.

The drafts D1-D4 (worlds_draft.yaml's adaptation_terrains; D1 became T7, D4 became T8), 40
episodes each on diagnostic fields 200000-200039, reset seeds 50000-50039 (6-7 min a pair on one
core):

    COBRA_WORLDS=results/terrain_design/t7t8_patchwork/worlds_draft.yaml python3 scripts/evaluate.py patches \\
        --terrains D1 D2 --episodes 40 --seeds 50000 --terrain-seeds 200000 200039 --workers 1 --json > premise_diag_D1D2.json

(the same with D3 D4). T7 and T8 of worlds.yaml on the held-out fields 100000-100039, reset seeds
30000-30039 and 30040-30079:

    python3 scripts/evaluate.py patches --terrains T7 T8 --episodes 40 --seeds S --workers 1 --json > premise_T78_S.json

The shipped Adaptors there, with touch and with its mean, on the same episodes (3 min a set
on one core):

    python3 scripts/evaluate.py touch --methods adaptive sac --terrains T7 T8 --episodes 40 --seeds S --workers 1 --json > touch_T78_S.json

C2 on T7 and T8 as Table 1 runs it (each library gait as its own policy in the terrain env, not
inside the Adaptors' library as above), at 80 episodes: the report's 40 (`gen_T78_30000.json`,
its T7 and T8 cells of these methods, copied out of the report of session 36 by `.venv/bin/python
results/terrain_design/t7t8_patchwork/t7t8.py extract results/evaluation.json`) and 40 more (4 min):

    python3 scripts/evaluate.py generalization --methods adaptive sac dr residual_T1 residual_T2 sidewave_T3 \
        residual_T4 wave_T5 residual_T6 --terrains T7 T8 --episodes 40 --seeds 30040 --workers 1 --json > gen_T78_30040.json

Then:

    .venv/bin/python results/terrain_design/t7t8_patchwork/t7t8.py
"""
import json
import sys
from pathlib import Path

from cobra_bringup.evaluation.patches import premise_table
from cobra_local_nav.learning.episodes import paired, summary

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parents[1] / "adaptors_patch4"))
from summary80 import table  # noqa: E402


def load(name: str) -> dict:
    return json.loads((HERE / name).read_text())


def pooled(first: dict, second: dict) -> dict:
    """{method: {terrain: summary}} over both sets, episode by episode."""
    if first["library"] != second["library"]:
        raise SystemExit("the two sets ran different libraries")
    return {m: {t: summary(list(first["returns"][m][t]["returns"]) + list(second["returns"][m][t]["returns"]))
                for t in first["returns"][m]} for m in first["returns"]}


TABLE1_METHODS = ["adaptive", "sac", "dr", "residual_T1", "residual_T2", "sidewave_T3", "residual_T4", "wave_T5",
                  "residual_T6"]


def c2_table(table1: dict, library) -> str:
    """C2 on T7 and T8: each Adaptor against DR and the best library gait, each its own policy
    (``table1``: {method: {terrain: summary}} of evaluate.py generalization, the same episodes)."""
    lines = ["| terrain | method | mean | / DR | z | best Mi | / best Mi | - best Mi | z |", "|---" * 9 + "|"]
    for t in ("T7", "T8"):
        best = max(library, key=lambda g: table1[g][t]["mean"])
        for m in ("adaptive", "sac"):
            c = table1[m][t]
            d_dr, d_mi = (paired(c["returns"], table1[o][t]["returns"]) for o in ("dr", best))
            lines.append(f"| {t} | {m} | {c['mean']:.1f} | {c['mean'] / table1['dr'][t]['mean']:.2f} | {d_dr['z']:.1f} | "
                         f"{best} ({table1[best][t]['mean']:.1f}) | {c['mean'] / table1[best][t]['mean']:.2f} | "
                         f"{d_mi['diff']:+.1f} ± {d_mi['sem']:.1f} | {d_mi['z']:.1f} |")
    return "\n".join(lines)


def extract(report_json: str) -> None:
    """gen_T78_30000.json: the T7 and T8 cells of TABLE1_METHODS out of an evaluate.py all's
    evaluation.json, with its episodes spelt out as the second set's are."""
    ev = json.loads(Path(report_json).read_text())
    g = ev["generalization"]
    first = (g["terrain_seeds"][0], g["seeds"][0])
    count = g["terrain_seeds"][1] - g["terrain_seeds"][0] + 1
    out = {"source": f"{report_json}: its T7 and T8 cells of these methods", "header": ev["header"],
           "returns": {m: {t: g["returns"][m][t] for t in ("T7", "T8")} for m in TABLE1_METHODS},
           "seeds": g["seeds"], "terrain_seeds": g["terrain_seeds"],
           "episodes": [[first[0] + k % count, first[1] + k] for k in range(g["episodes"])]}
    (HERE / "gen_T78_30000.json").write_text(json.dumps(out, indent=1))


if __name__ == "__main__" and sys.argv[1:2] == ["extract"]:
    extract(sys.argv[2])
elif __name__ == "__main__":
    for pair in ("D1D2", "D3D4"):
        d = load(f"premise_diag_{pair}.json")
        print(f"drafts {pair[:2]} and {pair[2:]}, diagnostic fields, 40 episodes:\n"
              + premise_table(d["returns"], d["library"], sorted(d["returns"]["oracle"])) + "\n")
    a, b = load("premise_T78_30000.json"), load("premise_T78_30040.json")
    cells = pooled(a, b)
    print("T7 and T8 (worlds.yaml), held-out fields, 80 episodes:\n" + premise_table(cells, a["library"], ["T7", "T8"]))
    print("\nevery method's mean, 80 episodes:")
    for m, c in cells.items():
        print(f"  {m:18s} " + "  ".join(f"{t} {c[t]['mean']:6.1f} ± {c[t]['sem']:.1f}" for t in sorted(c)))
    ga, gb = load("gen_T78_30000.json"), load("gen_T78_30040.json")
    table1 = pooled(dict(ga, library=a["library"]), dict(gb, library=a["library"]))
    print("\nC2 as Table 1 runs it (each gait its own policy), 80 episodes:\n" + c2_table(table1, a["library"]))
    print("\neach library gait, its own policy (Table 1) - inside the library (the premise), the same 80 episodes:")
    for g in a["library"]:
        print("  " + g.ljust(12) + "  ".join(
            f"{t} {paired(table1[g][t]['returns'], cells[g][t]['returns'])['diff']:+5.1f} ± "
            f"{paired(table1[g][t]['returns'], cells[g][t]['returns'])['sem']:.1f}" for t in ("T7", "T8")))
    residual = [g for g in a["library"] if g.startswith("residual_")]
    own, inside = ([v for g in residual for t in ("T7", "T8") for v in c[g][t]["returns"]] for c in (table1, cells))
    d = paired(own, inside)
    print(f"  pooled over the residual sidewinders ({', '.join(residual)}): {d['diff']:+.1f} ± {d['sem']:.1f} "
          f"(z {d['z']:.1f})")
    ta, tb = load("touch_T78_30000.json"), load("touch_T78_30040.json")
    for method in ("adaptive", "sac"):
        print(f"\n{method} on T7 and T8, 80 episodes:\n" + table(ta, tb, method, cells, a["library"], a["episodes"] + b["episodes"]))
