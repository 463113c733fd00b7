"""/local_nav's runtime stays apart from the learning code: the node module and every policy
it can run import no trainer, no training env, no Gymnasium and no Ray; the gaits and the
residual gaits not even MuJoCo (the Adaptors read the taxel layout, cobra_sim.tactile, which
does). Each probe runs in a fresh interpreter, so nothing a test imported before counts."""

import json
import subprocess
import sys

FORBIDDEN = ("gymnasium", "ray", "stable_baselines3", "tensorboard", "cma", "cobra_local_nav.learning",
             "cobra_sim.env", "cobra_sim.core")

PROBE = r"""
import json, sys
from pathlib import Path
import cobra_local_nav.local_nav_node  # noqa: F401  (the node's module, as /local_nav starts)
from cobra_local_nav.library import policies_dir
from cobra_local_nav.policy_registry import make_policy, policy_names
adaptors = sys.argv[1] == "adaptors"
def kind(name):
    manifest = policies_dir() / name / "manifest.json"
    return json.loads(manifest.read_text())["kind"] if manifest.is_file() else "scripted"
names = [n for n in policy_names() if (kind(n) == "adaptors") == adaptors]
for name in names:
    make_policy(name)
print(json.dumps({"names": names, "modules": sorted(sys.modules)}))
"""


def loaded(which: str) -> tuple[list[str], list[str]]:
    out = subprocess.run([sys.executable, "-c", PROBE, which], capture_output=True, text=True, timeout=300)
    assert out.returncode == 0, out.stderr[-2000:]
    result = json.loads(out.stdout.strip().splitlines()[-1])
    return result["names"], result["modules"]


def hits(modules: list[str], prefixes) -> list[str]:
    return [m for m in modules if any(m == p or m.startswith(p + ".") for p in prefixes)]


def test_the_gaits_and_residual_gaits_run_without_learning_code_or_mujoco():
    names, modules = loaded("gaits")
    assert {"scripted_sidewinding", "residual_T1", "M1", "rj"} <= set(names)
    assert hits(modules, FORBIDDEN + ("mujoco",)) == []
    assert "torch" in modules                     # the trained ones did load their networks


def test_the_adaptors_run_without_learning_code():
    names, modules = loaded("adaptors")
    assert {"adaptive", "sac"} <= set(names)
    assert hits(modules, FORBIDDEN) == []
