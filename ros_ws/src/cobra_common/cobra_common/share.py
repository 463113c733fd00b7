"""Locate files a package installs under share/<package>/ (config YAML, models).

colcon installs each package's ``config/`` into ``share/<package>/config``. The ament index
(``AMENT_PREFIX_PATH``, set by the scripts and by ``install/setup.bash``) finds it. A package
shipped to a Ray cluster carries its share/ folders inside it, as ``<package>/_share/``
(cobra_local_nav.learning.cluster): those come first, so that shipped code reads the files
shipped with it. When the index is not set up, the install layout (share/ beside lib/, for
an installed package that .venv's cobra_ws.pth put on the path) or, in the source tree, the
package's source folder is used instead.
"""

from __future__ import annotations

import importlib.util
from pathlib import Path


SHIPPED = "_share"


def share_file(package: str, *parts: str) -> Path:
    spec = importlib.util.find_spec(package)
    if spec is not None and spec.origin is not None:
        shipped = Path(spec.origin).resolve().parent / SHIPPED
        if shipped.is_dir() and shipped.joinpath(*parts).exists():
            return shipped.joinpath(*parts)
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
    if spec is not None and spec.origin is not None:
        origin = Path(spec.origin).resolve()
        # colcon's install layout, <prefix>/lib/pythonX.Y/site-packages/<package>/, with its
        # share/<package>/ beside lib/ (an installed package imported without the index)
        if len(origin.parents) > 4 and origin.parents[3].name == "lib":
            candidate = origin.parents[4].joinpath("share", package, *parts)
            if candidate.exists():
                return candidate
        candidate = origin.parent.parent.joinpath(*parts)       # the source tree
        if candidate.exists():
            return candidate
    raise FileNotFoundError(
        f"{'/'.join(parts)} of package {package} not found: build the workspace "
        "(python3 scripts/test.py or python3 scripts/run_stack.py do it) and source "
        "ros_ws/install/setup.bash")
