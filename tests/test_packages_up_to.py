"""Each package runs with what ``colcon build --packages-up-to X`` brings along, and no more:
every module of X imports with only the packages of that selection on the path (the
workspace's own installs of them). So nothing X needs is missing from its package.xml's
workspace dependencies: tests/test_package_deps.py checks the declarations against the
imports; this checks that colcon's graph of them is enough to run."""

import os
import subprocess
import sys
from pathlib import Path

import pytest

from conftest import ROOT

SRC = ROOT / "ros_ws" / "src"
INSTALL = ROOT / "ros_ws" / "install"
PACKAGES = sorted(p.name for p in SRC.iterdir() if (p / "package.xml").is_file())

PROBE = r"""
import importlib, pkgutil, sys
package, allowed, main = sys.argv[1], sys.argv[2].split(","), sys.argv[3]
sys.path[:] = [p for p in sys.path if not p.startswith(main) or any(p.startswith(a) for a in allowed)]
top = importlib.import_module(package)
for info in pkgutil.walk_packages(top.__path__, package + "."):
    importlib.import_module(info.name)
outside = sorted(m for m, mod in list(sys.modules.items())
                 if m.split(".")[0].startswith("cobra_") and getattr(mod, "__file__", None)
                 and not any(mod.__file__.startswith(a) for a in allowed))
assert not outside, f"loaded from outside colcon's --packages-up-to {package}: {outside}"
"""


def up_to(package: str) -> list[str]:
    """The packages ``colcon build --packages-up-to package`` builds."""
    colcon = Path(sys.executable).parent / "colcon"
    out = subprocess.run([str(colcon), "--log-base", os.devnull, "list", "--packages-up-to", package, "--names-only",
                          "--base-paths", str(SRC)],
                         capture_output=True, text=True, timeout=120, check=True)
    return out.stdout.split()


@pytest.mark.parametrize("package", PACKAGES)
def test_a_package_imports_with_only_what_colcon_builds_up_to_it(package):
    selection = up_to(package)
    assert package in selection
    allowed = [str(INSTALL / p) for p in selection]
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "AMENT_PREFIX_PATH")}
    env["PYTHONPATH"] = os.pathsep.join(str(s) for p in selection for s in (INSTALL / p).glob("lib/python3*/site-packages"))
    env["AMENT_PREFIX_PATH"] = os.pathsep.join(allowed)
    probe = subprocess.run([sys.executable, "-c", PROBE, package, ",".join(allowed), str(INSTALL)],
                           env=env, capture_output=True, text=True, timeout=600)
    assert probe.returncode == 0, f"--packages-up-to {package} selects {selection}:\n{probe.stderr[-3000:]}"
