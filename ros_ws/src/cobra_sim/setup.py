from glob import glob

from setuptools import find_packages, setup

package_name = "cobra_sim"

setup(
    name=package_name,
    version="0.1.0",
    packages=find_packages(exclude=["test"]),
    data_files=[
        ("share/ament_index/resource_index/packages", ["resource/" + package_name]),
        ("share/" + package_name, ["package.xml"]),
        ("share/" + package_name + "/config", glob("config/*.yaml")),
        ("bin", ["scripts/ros2"]),    # the ros2 CLI subset, on PATH once the workspace is sourced
    ],
    install_requires=["setuptools"],
    extras_require={"test": ["pytest"]},
    zip_safe=True,
    maintainer="COBRA navigation team",
    maintainer_email="cobra-nav@example.org",
    description="MuJoCo simulation of the COBRA snake robot: model, terrains, caves, tactile skin, Gymnasium env.",
    license="Apache-2.0",
    entry_points={"console_scripts": ["cobra_sim_node = cobra_sim.sim_node:main"]},
)
