from glob import glob

from setuptools import find_packages, setup

package_name = "cobra_viz"

setup(
    name=package_name,
    version="0.1.0",
    packages=find_packages(exclude=["test"]),
    data_files=[
        ("share/ament_index/resource_index/packages", ["resource/" + package_name]),
        ("share/" + package_name, ["package.xml"]),
        ("share/" + package_name + "/config", glob("config/*.json")),
    ],
    install_requires=["setuptools"],
    extras_require={"test": ["pytest"]},
    zip_safe=True,
    maintainer="COBRA navigation team",
    maintainer_email="cobra-nav@example.org",
    description="The 3D scene of a running stack in Foxglove's schemas, and the live Foxglove view.",
    license="Apache-2.0",
)
