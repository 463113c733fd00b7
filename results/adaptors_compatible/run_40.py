"""Library gaits, scripted switches and switches with errors put in, over a library of our choosing,
on the held-out episodes of each P of draft 2 that a premise file ran (the same (field, reset seed)
pairs, so that every file here pairs with premise_40.json and with each other). Writes OUT (JSON,
paired_table.py's format):

    COBRA_WORLDS=results/terrain_design/patchwork/worlds_draft.yaml .venv/bin/python \\
        results/adaptors_compatible/run_40.py METHOD OUT --library G1,G2,.. [--phase shared] \\
        [--switch '{"tilted": "sidelag_T3", "level": "sidelag_T6"}'] [--processes 2] [--episodes N] [--terrains P3 ..]

METHOD: a gait of --library (every joint on it) or one of patches.SWITCHES; --switch: the switch's
kwargs changed from its spec (with "flip": oracle.FlipErrors' kwargs). The library's gaits are
the shipped ones and this folder's policies/ (the waves exported here, not shipped): both are
linked into one temporary policies folder, passed on as COBRA_POLICIES (library.policies_dir).
"""
import argparse
import json
import multiprocessing as mp
import os
import tempfile
from pathlib import Path

from cobra_bringup.evaluation.patches import patch_cell
from cobra_local_nav.learning.episodes import summary

HERE = Path(__file__).resolve().parent
PREMISE = HERE.parent / "terrain_design" / "patchwork" / "premise_40.json"


def policies_with_ours(tmp: Path) -> Path:
    """A policies folder: links to every shipped policy and to each of this folder's policies/
    (ours in place of a shipped one of the same name)."""
    from cobra_local_nav.library import linked_policies
    return linked_policies(tmp, {f.name: f for f in (HERE / "policies").iterdir() if f.is_dir()})


p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
p.add_argument("method")
p.add_argument("out", type=Path)
p.add_argument("--library", required=True, type=lambda s: tuple(s.split(",")))
p.add_argument("--phase", default="independent", choices=("independent", "shared"))
p.add_argument("--switch", default="{}", type=json.loads)
p.add_argument("--processes", type=int, default=2)
p.add_argument("--premise", type=Path, default=PREMISE)
p.add_argument("--episodes", type=int, default=None, help="the premise's first N episodes only (a screening)")
p.add_argument("--terrains", nargs="+", default=None, help="these P only (default: every P the premise ran)")
args = p.parse_args()
premise = json.loads(args.premise.read_text())
seeds = [tuple(e) for e in premise["episodes"]][:args.episodes]
jobs = [(args.method, t, seeds, args.library, {"phase": args.phase}, args.switch)
        for t in sorted(premise["returns"]["oracle"]) if args.terrains is None or t in args.terrains]
if __name__ == "__main__":
    with tempfile.TemporaryDirectory() as tmp:
        os.environ["COBRA_POLICIES"] = str(policies_with_ours(Path(tmp)))     # the workers inherit it
        with mp.get_context("spawn").Pool(args.processes) as pool:
            cells = pool.map(patch_cell, jobs)
    args.out.write_text(json.dumps({"returns": {args.method: {t: summary(r) for _, t, r in cells}},
                                    "phase": args.phase, "switch_changed": args.switch,
                                    "episodes": [list(e) for e in seeds], "library": list(args.library)}, indent=1))
    for _, t, r in cells:
        print(t, round(summary(r)["mean"], 1))
