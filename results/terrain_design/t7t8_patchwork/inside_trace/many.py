"""residual_T6 on T7 over the 160 held-out episodes of ../t7t8_160.py, four ways (trace.py's
setup): its own env, inside the library as shipped, and inside with trace.py's two alignments
(session 42; about 1 s an episode on one core):

    .venv/bin/python many.py own | inside | inside f32 | inside f32 order     # writes returns_<mode>.json here
    .venv/bin/python many.py report                                            # many.txt

The own and as-shipped runs must give the returns of ../gen_T78_*.json and ../premise_T78_*.json
episode by episode; the report then says on how many episodes each aligned run equals the own run
and pairs every run against it, and gives the own-inside gap of every gait cell on T7 and T8.
"""
import json
import sys
import time
from pathlib import Path

import numpy as np
import torch

torch.set_num_threads(1)
HERE = Path(__file__).resolve().parent
from cobra_local_nav.learning.episodes import episode_pairs, paired, run_episodes  # noqa: E402

SETS = (30000, 30040, 30080, 30120)
FIELDS = (100000, 100039)
MODES = ("own", "inside", "insidef32", "insidef32order")


def episodes() -> list:
    return [p for s in SETS for p in episode_pairs(s, 40, FIELDS)]


def recorded(kind: str, method: str = "residual_T6", terrain: str = "T7") -> list[float]:
    """``method``'s returns on ``terrain`` in the committed evaluate.py files: gen (own) or premise (inside)."""
    out = []
    for s in SETS:
        d = json.loads((HERE.parent / f"{kind}_T78_{s}.json").read_text())
        out += d["returns"][method][terrain]["returns"]
    return out


def report() -> str:
    runs = {m: json.loads((HERE / f"returns_{m}.json").read_text()) for m in MODES if (HERE / f"returns_{m}.json").exists()}
    own = np.array(runs["own"])
    lines = [f"residual_T6 on T7, {len(own)} held-out episodes (fields {FIELDS[0]}-{FIELDS[1]}, reset seeds {SETS[0]}-{SETS[-1] + 39})",
             f"own run equals ../gen_T78_*.json: {np.allclose(own, recorded('gen'), atol=1e-6)}",
             f"as-shipped inside run equals ../premise_T78_*.json: {np.allclose(runs['inside'], recorded('premise'), atol=1e-6)}",
             "", "| run | mean ± sem | equal to own (episodes) | own - run ± sem | z |", "|---|---|---|---|---|"]
    for m, r in runs.items():
        r = np.array(r)
        d = paired(own, r)
        eq = int(np.sum(np.abs(own - r) < 1e-9))
        sem = r.std(ddof=1) / np.sqrt(len(r))
        z = d["diff"] / d["sem"] if d["sem"] > 0 else float("nan")
        lines.append(f"| {m} | {r.mean():.1f} ± {sem:.1f} | {eq} of {len(r)} | {d['diff']:+.1f} ± {d['sem']:.1f} | {z:.1f} |")
    library = json.loads((HERE.parent / f"premise_T78_{SETS[0]}.json").read_text())["library"]
    lines += ["", "Every gait cell of the committed files, own - inside (why residual_T6 on T7 was traced):", "",
              "| terrain | gait | own - inside ± sem | z |", "|---|---|---|---|"]
    for terrain in ("T7", "T8"):
        for g in library:
            d = paired(recorded("gen", g, terrain), recorded("premise", g, terrain))
            lines.append(f"| {terrain} | {g} | {d['diff']:+.1f} ± {d['sem']:.1f} | {d['z']:.1f} |")
    return "\n".join(lines)


if __name__ == "__main__":
    if sys.argv[1] == "report":
        text = report()
        (HERE / "many.txt").write_text(text + "\n")
        print(text)
        raise SystemExit
    import importlib.util          # trace.py by its path: the name is also the standard library's
    spec = importlib.util.spec_from_file_location("inside_trace", HERE / "trace.py")
    trace = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(trace)
    setup = trace.setup
    mode = "".join(sys.argv[1:])
    t0 = time.time()
    env, policy = setup(sys.argv[1], len(sys.argv) > 2, len(sys.argv) > 3, first_field=FIELDS[0])
    ret = [e["return"] for e in run_episodes(env, policy, episodes())]
    (HERE / f"returns_{mode}.json").write_text(json.dumps(ret))
    print(mode, f"{np.mean(ret):.1f}", f"{time.time() - t0:.0f} s", file=sys.stderr)
