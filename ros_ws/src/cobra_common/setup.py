from glob import glob

from setuptools import find_packages, setup

package_name = "cobra_common"

setup(
    name=package_name,
    version="0.1.0",
    packages=find_packages(exclude=["test"]),
    data_files=[
        ("share/ament_index/resource_index/packages", ["resource/" + package_name]),
        ("share/" + package_name, ["package.xml"]),
        ("share/" + package_name + "/config", glob("config/*.yaml")),
    ],
    install_requires=["setuptools"],
    extras_require={"test": ["pytest"]},
    zip_safe=True,
    maintainer="COBRA navigation team",
    maintainer_email="cobra-nav@example.org",
    description="What every COBRA package shares: the interface contract (from robot.yaml), the node main "
                "and spin loop, health and /diagnostics, message checks, the lockstep stamp buffer, the "
                "config schema and the package share lookup.",
    license="Apache-2.0",
)
