"""The screen's table: the switch with the rough gait against the switch without it on the same
episodes (on T3 and T5 from the screen's own file, on P1-P6 from
../../adaptors_compatible/patch4_v2/joint_B_t17_reach1.json), paired:

    .venv/bin/python results/adaptors_patch4/rough_screen/table.py results/adaptors_patch4/rough_screen/rough_1.6_0.9.json
"""
import json
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent))
from premise import first_set  # noqa: E402

from cobra_local_nav.learning.episodes import paired  # noqa: E402

data = json.loads(Path(sys.argv[1]).read_text())
joint, episodes, _ = first_set("joint_B_t17_reach1")
if [list(e) for e in episodes] != data["episodes"]:
    raise SystemExit("the screen ran other episodes than patch4_v2's: no paired comparison")
print("| terrain | with wave_T5 where rough | without | difference | z |")
print("|---|---|---|---|---|")
for t, cell in data["returns"]["rough"].items():
    other = data["returns"]["base"][t]["returns"] if t in data["returns"]["base"] else joint[t]
    d = paired(cell["returns"], other)
    print(f"| {t} | {cell['mean']:.1f} | {sum(other) / len(other):.1f} | {d['diff']:+.1f} ± {d['sem']:.1f} | {d['z']:.1f} |")
