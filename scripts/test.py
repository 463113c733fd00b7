#!/usr/bin/env python3
"""The test command: bootstrap (.venv, requirements, colcon build), then run every test.

    python3 scripts/test.py            # colcon test on ros_ws, then pytest tests/
    python3 scripts/test.py -k tactile # extra arguments go to both pytest runs

Unit tests live in each package's test/ folder and run under ``colcon test``; cross-package
and end-to-end tests live in tests/. Each test gets ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST
and a ROS_DOMAIN_ID of this run's own (tests/conftest.py), so nothing leaves loopback.
"""

import os
import subprocess
import sys
import time

from _bootstrap import ROOT, WS, bootstrap, say


def main() -> int:
    bootstrap()
    extra = sys.argv[1:]
    os.environ.setdefault("ROS_DOMAIN_ID", str(100 + os.getpid() % 100))
    os.environ.setdefault("MPLBACKEND", "Agg")
    start = time.monotonic()
    say("colcon test (package unit tests)")
    pytest_args = ["--pytest-args", "-q", "-p", "no:cacheprovider", *extra] if extra else \
        ["--pytest-args", "-q", "-p", "no:cacheprovider"]
    colcon = subprocess.run(["colcon", "test", "--event-handlers", "console_direct+",
                             "--base-paths", "src", *pytest_args], cwd=WS)
    results = subprocess.run(["colcon", "test-result", "--verbose"], cwd=WS)
    say("pytest tests/ (cross-package and end-to-end tests)")
    e2e = subprocess.run([sys.executable, "-m", "pytest", "-q", "-p", "no:cacheprovider", "--durations=15",
                          str(ROOT / "tests"), *extra], cwd=ROOT)      # the 15 slowest, for a slow machine
    failed = [name for name, rc in (("colcon test", colcon.returncode),
                                    ("colcon test-result", results.returncode),
                                    ("pytest tests/", e2e.returncode)) if rc != 0]
    say(f"all tests finished in {time.monotonic() - start:.0f} s: "
        + ("FAILED: " + ", ".join(failed) if failed else "everything passed"))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
