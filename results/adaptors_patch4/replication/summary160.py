"""The shipped Adaptors on P1-P6 at 160 paired held-out episodes a P (session 39): the 80 of
before (reset seeds 30000-30079) and a replication of 80 more (30080-30159), on the same fields
100000-100039, against each P's best single gait of the library and the per-patch oracle.

The new sets, each on worlds.yaml's P1-P6 (30 min and 8 min on one core):

    python3 scripts/evaluate.py patches --episodes 40 --seeds S --library residual_T1 residual_T2 \\
        sidewave_T3 residual_T4 wave_T5 residual_T6 --workers 1 --json > premise_seedsS.json
    python3 scripts/evaluate.py touch --methods adaptive sac --terrains P1 P2 P3 P4 P5 P6 \\
        --episodes 40 --seeds S --workers 1 --json > touch_seedsS.json

for S in 30080 and 30120. The sets of before: P1-P4 and P6 from ../../adaptors_compatible/patch4_v2/
and ../premise_seeds30040.json (their P1-P4 and P6 are worlds.yaml's), with the touch files in
../dec_reach1_B4/ and ../central_B4/; P5 (redesigned in session 35) from ../p5_040/. Then:

    .venv/bin/python results/adaptors_patch4/replication/summary160.py

prints, for each Adaptor, the replication alone (80 episodes) and the 160 pooled (summary80's
table: the best single gait is chosen by its mean over the same episodes).
"""
import json
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent))
from summary80 import table  # noqa: E402

from cobra_local_nav.learning.episodes import summary  # noqa: E402

P = ("P1", "P2", "P3", "P4", "P5", "P6")
LIBRARY = ["residual_T1", "residual_T2", "sidewave_T3", "residual_T4", "wave_T5", "residual_T6"]
FOLDER = {"adaptive": "dec_reach1_B4", "sac": "central_B4"}
NEW = (30080, 30120)


def load(path) -> dict:
    return json.loads(Path(path).read_text())


def premise_set(seed: int) -> tuple[dict, list]:
    """({method: {P: returns}} of one set of 40 for the library and the oracle, its episodes)."""
    if seed in NEW:
        data = load(HERE / f"premise_seeds{seed}.json")
        if data["library"] != LIBRARY:
            raise SystemExit(f"set {seed} ran the library {data['library']}")
        return {m: {t: data["returns"][m][t]["returns"] for t in P} for m in LIBRARY + ["oracle"]}, data["episodes"]
    p5 = load(HERE.parent / "p5_040" / f"premise_040_{seed}.json")
    if seed == 30000:
        first = {m: load(HERE.parents[1] / "adaptors_compatible" / "patch4_v2" / f"{m}.json") for m in LIBRARY + ["oracle"]}
        cells = {m: next(iter(d["returns"].values())) for m, d in first.items()}
        episodes = first["oracle"]["episodes"]
    else:
        second = load(HERE.parent / "premise_seeds30040.json")
        cells, episodes = second["returns"], second["episodes"]
    if p5["episodes"] != episodes:
        raise SystemExit(f"set {seed}: P5's premise ran other episodes")
    return {m: {t: list((p5["returns"][m] if t == "P5" else cells[m])[t]["returns"]) for t in P}
            for m in LIBRARY + ["oracle"]}, episodes


def touch_set(seed: int, method: str) -> dict:
    """evaluate.py touch --json of one set for ``method``, P5 from its own file before session 39."""
    if seed in NEW:
        return load(HERE / f"touch_seeds{seed}.json")
    name = "touch_40.json" if seed == 30000 else f"touch_seeds{seed}.json"
    data = load(HERE.parent / FOLDER[method] / name)
    p5 = load(HERE.parent / "p5_040" / f"{method}_{seed}.json")
    if p5["episodes"] != data["episodes"]:
        raise SystemExit(f"set {seed}: {method}'s P5 ran other episodes")
    data["touch"][method]["P5"] = p5["touch"][method]["P5"]
    return data


def merged(parts: list[dict], method: str) -> dict:
    """Several touch sets as one (their episodes one after another)."""
    return {"episodes": [e for p in parts for e in p["episodes"]],
            "touch": {method: {t: {k: [v for p in parts for v in p["touch"][method][t][k]] for k in ("as_is", "mean_touch")}
                               for t in P}}}


def report(seeds: tuple, method: str) -> str:
    sets = [premise_set(s) for s in seeds]
    episodes = [e for _, eps in sets for e in eps]
    cells = {m: {t: summary([r for c, _ in sets for r in c[m][t]]) for t in P} for m in LIBRARY + ["oracle"]}
    touch = [touch_set(s, method) for s in seeds]
    for (_, eps), t in zip(sets, touch):
        if t["episodes"] != eps:
            raise SystemExit(f"{method}: a touch file ran other episodes than its premise set")
    half = len(seeds) // 2
    return table(merged(touch[:half], method), merged(touch[half:], method), method, cells, LIBRARY, episodes)


if __name__ == "__main__":
    for method in ("adaptive", "sac"):
        for seeds, what in ((NEW, "the replication alone (reset seeds 30080-30159, 80 episodes a P)"),
                            ((30000, 30040) + NEW, "pooled (reset seeds 30000-30159, 160 episodes a P)")):
            if all(s not in NEW or (HERE / f"premise_seeds{s}.json").exists() for s in seeds):
                print(f"{method}, {what}:\n\n{report(seeds, method)}\n")
    if "--before" in sys.argv:      # the 80 of before, as a check against summary80.txt and p5.txt
        for method in ("adaptive", "sac"):
            print(f"{method}, before (30000-30079):\n\n{report((30000, 30040), method)}\n")
