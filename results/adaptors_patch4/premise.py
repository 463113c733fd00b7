"""The premise on worlds.yaml's P1-P6 (the 4 m patchworks) over the new library, at 80 paired
held-out episodes a P: ../adaptors_compatible/patch4_v2/'s cells (reset seeds 30000-30039) and
premise_seeds30040.json (`COBRA_WORLDS=results/adaptors_compatible/worlds_patch4.yaml python3
scripts/evaluate.py patches --episodes 40 --seeds 30040 --library residual_T1 residual_T2
sidewave_T3 residual_T4 wave_T5 residual_T6 --workers 1 --json`), pooled episode by episode
(cobra_bringup.evaluation.patches.premise_table: the premise holds where the best single gait
scores at most 0.9x the oracle):

    .venv/bin/python results/adaptors_patch4/premise.py
"""
import json
from pathlib import Path

from cobra_bringup.evaluation.patches import premise_table
from cobra_local_nav.learning.episodes import summary

HERE = Path(__file__).resolve().parent
FIRST = HERE.parent / "adaptors_compatible" / "patch4_v2"


def first_set(stem: str) -> tuple[dict, list, list]:
    """({P: returns} of the first set's file ``stem`` (patch4_v2's, one method each), its episodes,
    its library)."""
    data = json.loads((FIRST / f"{stem}.json").read_text())
    (_, cells), = data["returns"].items()
    return {t: list(c["returns"]) for t, c in cells.items()}, data["episodes"], data["library"]


def pooled_cells() -> tuple[dict, list, list]:
    """({method: {P: summary}} for the library's gaits and the oracle over both sets, the library,
    the episodes in order: the first set's then the second's)."""
    second = json.loads((HERE / "premise_seeds30040.json").read_text())
    library, pooled, episodes = second["library"], {}, None
    for method in [*library, "oracle"]:
        cells, first_episodes, first_library = first_set(method)
        if first_library != library:
            raise SystemExit(f"{method}: the two sets ran different libraries")
        episodes = first_episodes + second["episodes"]
        pooled[method] = {t: summary(cells[t] + list(second["returns"][method][t]["returns"])) for t in sorted(cells)}
    return pooled, library, episodes


if __name__ == "__main__":
    pooled, library, _ = pooled_cells()
    print(premise_table(pooled, library, sorted(pooled["oracle"])))
