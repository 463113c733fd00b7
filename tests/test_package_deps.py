"""Every package declares what it uses: each import of a package's code (and of its tests) is an
exec_depend (or, for the tests, a test_depend) of its package.xml, so that
``colcon build --packages-up-to X`` brings along all that X needs."""

import ast
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

SRC = Path(__file__).resolve().parents[1] / "ros_ws" / "src"
PACKAGES = sorted(p.name for p in SRC.iterdir() if (p / "package.xml").is_file())
# import name -> the package.xml key (rosdep's name for it, or a workspace/ROS package's own)
PYTHON_KEYS = {"numpy": "python3-numpy", "yaml": "python3-yaml", "jsonschema": "python3-jsonschema",
               "numba": "python3-numba", "mujoco": "python3-mujoco", "gymnasium": "python3-gymnasium",
               "torch": "python3-torch", "safetensors": "python3-safetensors", "ray": "python3-ray",
               "cma": "python3-cma", "matplotlib": "python3-matplotlib", "mpl_toolkits": "python3-matplotlib", "PIL": "python3-pil",
               "hypothesis": "python3-hypothesis", "pytest": "python3-pytest", "foxglove": "python3-foxglove-sdk",
               "mcap": "python3-mcap", "rosbags": "python3-rosbags", "websockets": "python3-websockets",
               "imageio": "python3-imageio", "tqdm": "python3-tqdm", "tensorboard": "python3-tensorboard",
               "ruamel": "python3-ruamel.yaml", "stable_baselines3": "python3-stable-baselines3"}
FAKE = {"no_such_package_here"}                   # imported by a test to see the missing-module error
ROS = ("rclpy", "ament_index_python", "builtin_interfaces", "rcl_interfaces", "rosidl_runtime_py")


def imports(path: Path) -> set[str]:
    """Top-level names of every absolute import in a file, at any depth (lazy imports too)."""
    names = set()
    for node in ast.walk(ast.parse(path.read_text(), str(path))):
        if isinstance(node, ast.Import):
            names |= {a.name.split(".")[0] for a in node.names}
        elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
            names.add(node.module.split(".")[0])
    return names


def key(name: str) -> str | None:
    """The package.xml key of an import, None for the standard library."""
    if name in sys.stdlib_module_names or name == "__future__" or name in FAKE:
        return None
    if name in PYTHON_KEYS:
        return PYTHON_KEYS[name]
    if name.startswith("cobra_") or name.endswith("_msgs") or name in ROS:
        return name
    raise AssertionError(f"import {name!r}: add its package.xml key to PYTHON_KEYS")


def declared(package: str) -> tuple[set[str], set[str]]:
    root = ET.parse(SRC / package / "package.xml").getroot()
    run = {e.text.strip() for tag in ("exec_depend", "depend") for e in root.iter(tag)}
    return run, run | {e.text.strip() for e in root.iter("test_depend")}


@pytest.mark.parametrize("package", PACKAGES)
def test_every_import_is_declared(package):
    run, test = declared(package)
    missing = []
    for path in sorted((SRC / package).rglob("*.py")):
        if path.name == "setup.py":                # the build's own (ament_python: setuptools)
            continue
        part = path.relative_to(SRC / package).parts[0]
        allowed = test if part == "test" else run
        for name in imports(path):
            k = key(name)
            if k is not None and k != package and k not in allowed:
                missing.append(f"{path.relative_to(SRC)}: import {name} needs <{'test_' if part == 'test' else 'exec_'}depend>{k}")
    assert not missing, "\n".join(sorted(set(missing)))


def test_the_workspace_graph_has_no_cycle():
    graph = {p: {d for d in declared(p)[0] if d in PACKAGES} for p in PACKAGES}
    done, stack = set(), []

    def visit(p):
        assert p not in stack, f"dependency cycle: {' -> '.join(stack + [p])}"
        if p in done:
            return
        stack.append(p)
        for d in graph[p]:
            visit(d)
        stack.pop()
        done.add(p)
    for p in PACKAGES:
        visit(p)
    assert graph["cobra_common"] == set()          # the common package depends on no other of ours
