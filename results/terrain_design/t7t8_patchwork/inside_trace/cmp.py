"""Step-by-step differences between trace.py's own run and another of its runs (argument: its .pkl)."""
import os
import pickle, numpy as np
OUT = os.environ.get("OUT", "/tmp/inside_gap")
a = pickle.load(open(os.path.join(OUT, "own.pkl"), "rb")); import sys; b = pickle.load(open(sys.argv[1], "rb"))
print(len(a["obs"]), len(b["obs"]), len(a["inp"]), len(b["inp"]))
names = [f"q{i}" for i in range(11)] + ["g0","g1","g2","gx","gy","gz","ax","ay","az","ang","sign","moving"]
for t in range(min(len(a["obs"]), len(b["obs"]))):
    do = np.abs(a["obs"][t] - b["obs"][t]); dp = np.abs(np.array(a["pose"][t]) - np.array(b["pose"][t]))
    da = np.abs(a["act"][t] - b["act"][t]); di = np.abs(a["inp"][t] - b["inp"][t])
    k = int(do.argmax())
    print(f"t={t:2d} obs {do.max():.2e} ({names[k]}) pose {dp.max():.2e} act {da.max():.2e} inp {di.max():.2e} (argmax {int(di.argmax())})"
          f"  sign/moving own {a['obs'][t][21:]} in {b['obs'][t][21:]}")
    if t > 70: break
