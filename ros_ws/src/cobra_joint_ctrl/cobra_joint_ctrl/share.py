"""Locate files a package installs under share/<package>/ (config YAML, models).

colcon installs each package's ``config/`` into ``share/<package>/config``. The ament index
(``AMENT_PREFIX_PATH``, set by the scripts and by ``install/setup.bash``) finds it. When the
index is not set up, for example when a module is run from the source tree, the package's
source folder is used instead.
"""

from __future__ import annotations

import importlib.util
from pathlib import Path


def share_file(package: str, *parts: str) -> Path:
    try:
        from ament_index_python.packages import PackageNotFoundError, get_package_share_directory
        try:
            candidate = Path(get_package_share_directory(package)).joinpath(*parts)
            if candidate.exists():
                return candidate
        except (PackageNotFoundError, OSError):  # not indexed, or AMENT_PREFIX_PATH unset
            pass
    except ImportError:  # ament_index_python comes with the ros-jazzy wheels
        pass
    spec = importlib.util.find_spec(package)
    if spec is not None and spec.origin is not None:
        candidate = Path(spec.origin).resolve().parent.parent.joinpath(*parts)
        if candidate.exists():
            return candidate
    raise FileNotFoundError(
        f"{'/'.join(parts)} of package {package} not found: build the workspace "
        "(python3 scripts/test.py or python3 scripts/run_stack.py do it) and source "
        "ros_ws/install/setup.bash")
