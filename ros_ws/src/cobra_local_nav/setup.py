from glob import glob
from pathlib import Path

from setuptools import find_packages, setup

package_name = "cobra_local_nav"
# The shipped policies (policies/<name>/: weights, manifest, curves), installed to
# share/cobra_local_nav/policies/<name>/ where cobra_local_nav.library finds them.
POLICIES = [("share/" + package_name + "/" + str(d), [str(f) for f in sorted(d.iterdir()) if f.is_file()])
            for d in sorted(Path("policies").glob("*")) if d.is_dir()]

setup(
    name=package_name,
    version="0.1.0",
    packages=find_packages(exclude=["test"]),
    data_files=[
        ("share/ament_index/resource_index/packages", ["resource/" + package_name]),
        ("share/" + package_name, ["package.xml"]),
        ("share/" + package_name + "/config", glob("config/*.yaml")),
        ("share/" + package_name + "/policies", glob("policies/*.md")),
        *POLICIES,
    ],
    install_requires=["setuptools"],
    extras_require={"test": ["pytest"]},
    zip_safe=True,
    maintainer="COBRA navigation team",
    maintainer_email="cobra-nav@example.org",
    description="CPG gait generation, gait library and tactile Adaptors for COBRA local navigation.",
    license="Apache-2.0",
    entry_points={"console_scripts": ["local_nav_node = cobra_local_nav.local_nav_node:main"]},
)
