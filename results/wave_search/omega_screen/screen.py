"""Screen (session 43): does a faster wave pay on T5? T5's CMA-ES wave pushed omega to its bound
(5 rad/s, the action range of cpg.action_bounds and gaits.FIELDS, after the public
re-implementation's; results/wave_search/README.md), so the bound might hold T5's gait back.
Here the bound is widened to W = 12 rad/s in this process only (the modules' tables patched
before any env is made; nothing shipped changes), and a steered wave runs at each omega on
training fields 0-39 (reset seeds 10000..), paired with the first omega of the list.

    /path/to/wpy screen.py T5 lateral_rolling "[0,0,0,0,0,0,0]" 5,6,7,8,10 40 preset     # preset.log
    /path/to/wpy screen.py T5 lateral_rolling "[0.16378681,0.10178447,0.00995853,0.01485289,0.10511256,0.11801187,0.0317273]" 5,6,7 80 wave_T5

(run with the workspace's environment, e.g. from the repository root
``.venv/bin/python -c "import os,sys; sys.path.insert(0,'scripts'); from _bootstrap import workspace_env;
os.execve(sys.executable, [sys.executable] + sys.argv[1:], workspace_env())" results/wave_search/omega_screen/screen.py ...``).
x is a wave's 7 numbers (wave_T5's in the second line); its omega field is replaced by the
target omega. Writes screen_TERRAIN_BASE_TAG.json beside this file."""
import sys, json
import numpy as np
W = 12.0
import cobra_local_nav.gaits as gaits
gaits.FIELDS["omega"] = (-W, W)
import cobra_local_nav.cpg as cpg
_ab = cpg.action_bounds
def action_bounds(n=11):
    lo, hi = _ab(n); lo[n:2*n], hi[n:2*n] = -W, W; return lo, hi
cpg.action_bounds = action_bounds
import cobra_local_nav.residual as residual
residual.action_bounds = action_bounds
import cobra_local_nav.learning.cpg_env as cpg_env
if hasattr(cpg_env, "action_bounds"): cpg_env.action_bounds = action_bounds
from cobra_local_nav.learning.rollout import make_env
from cobra_local_nav.learning.episodes import run_episodes, episode_pairs
from cobra_local_nav.learning.wave_search import wave_policy
terrain = sys.argv[1]; base = sys.argv[2]; x0 = np.array(json.loads(sys.argv[3]), float); omegas = [float(v) for v in sys.argv[4].split(",")]
n_ep = int(sys.argv[5]) if len(sys.argv) > 5 else 40
env = make_env({"id": "CobraCPG-v0", "kwargs": {"tactile": False, "action": "full", "terrain": terrain,
                "terrain_seeds": [0, 9999], "episode_time": 30.0}})
print("action space omega", env.action_space.low[11], env.action_space.high[11], flush=True)
seeds = episode_pairs(10000, n_ep, (0, 39))
g = gaits.get_gait(base)
res = {}
for om in omegas:
    x = x0.copy()
    # x0's omega field was in units of the old half range (5): keep its omega shift in rad/s, then set the target
    x[4] = (om - g.omega) / W
    r = [e["return"] for e in run_episodes(env, wave_policy(base, x), seeds)]
    res[om] = r
    d = np.array(r) - np.array(res[omegas[0]])
    print(f"{terrain} {base} omega {om:5.1f}: {np.mean(r):6.1f} ± {np.std(r, ddof=1)/np.sqrt(len(r)):4.1f}   vs omega {omegas[0]}: {d.mean():+6.1f} ± {d.std(ddof=1)/np.sqrt(len(d)) if len(d)>1 else 0:4.1f}", flush=True)
from pathlib import Path
tag = sys.argv[6] if len(sys.argv) > 6 else "x"
(Path(__file__).resolve().parent / f"screen_{terrain}_{base}_{tag}.json").write_text(json.dumps({str(k): v for k, v in res.items()}))
