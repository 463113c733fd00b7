"""Print the touch probe's tables from the JSON files beside this script (README.md)."""
import json
from pathlib import Path

from cobra_bringup.evaluation.touch_probe import probe_table

for path in sorted(Path(__file__).parent.glob("*.json")):
    result = json.loads(path.read_text())
    print(f"## {path.stem} (drive {result.get('drive', 'library')}, steps {result['steps']}, {result['wall_s']} s)\n")
    print(probe_table(result), "\n")
