"""The planner package is still a shell (issue 4 fills it); it must build and import."""

import importlib


def test_package_imports():
    module = importlib.import_module("cobra_planner")
    assert "A*" in module.__doc__
