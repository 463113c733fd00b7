"""A scripted switch of cobra_bringup.evaluation.patches.SWITCHES (tilt_switch, skin_switch) on the
held-out episodes of each P of draft 2 that a premise file ran (the same (field, reset seed)
pairs), so that it and the clones compare episode by episode. Writes OUT (JSON):

    COBRA_WORLDS=results/terrain_design/patchwork/worlds_draft.yaml .venv/bin/python \\
        results/adaptors_skin_switch/switch_40.py METHOD PREMISE OUT [PROCESSES [PHASE [SWITCH_JSON]]]

PHASE: the CPG bank's (CobraAdaptive-v0 ``phase``: independent, the default, or shared);
SWITCH_JSON: the switch's kwargs changed from its spec, e.g. '{"hysteresis_deg": 4.0}'.
The premise's library is the switch's. This is ../adaptors_compatible/run_40.py with these
arguments, the form the commands in README.md were written in.
"""
import json
import subprocess
import sys
from pathlib import Path

method, premise, out = sys.argv[1:4]
processes, phase, changed = (sys.argv[4:] + ["2", "independent", "{}"][len(sys.argv[4:]):])[:3]
library = json.loads(Path(premise).read_text())["library"]
run_40 = Path(__file__).resolve().parents[1] / "adaptors_compatible" / "run_40.py"
sys.exit(subprocess.run([sys.executable, str(run_40), method, out, "--premise", premise, "--library", ",".join(library),
                         "--processes", processes, "--phase", phase, "--switch", changed]).returncode)
