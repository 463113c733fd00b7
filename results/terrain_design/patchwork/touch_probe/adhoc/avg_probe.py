"""Touch probe with the skin averaged over the last `window` control ticks (monkeypatched)."""
import sys, json, collections, numpy as np
window = int(sys.argv[1]); steps, val_steps = int(sys.argv[2]), int(sys.argv[3]); out = sys.argv[4]
terrains = sys.argv[5].split(",") if len(sys.argv) > 5 else ["P1", "P2", "P3", "P4", "P5", "P6"]
from cobra_sim.env import CobraTerrainEnv
orig = CobraTerrainEnv.advance
def advance(self, targets):
    ok = orig(self, targets)
    if window > 1:
        q = getattr(self, "_tq", None)
        if q is None or q.maxlen != window:
            q = self._tq = collections.deque(maxlen=window)
        q.append(self.sim.tactile())
        self._tactile = np.mean(q, 0)
    return ok
CobraTerrainEnv.advance = advance
from cobra_bringup.evaluation.touch_probe import run, probe_table
from cobra_local_nav.library import LIBRARY_WAVE_T3
res = run(terrains, list(LIBRARY_WAVE_T3), steps, val_steps, (0, 9999), (100000, 100039), workers=1)
res["window"] = window
json.dump(res, open(out, "w"), default=lambda o: o.tolist() if hasattr(o, "tolist") else str(o))
print(probe_table(res))
