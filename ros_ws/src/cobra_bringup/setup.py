from setuptools import find_packages, setup

package_name = "cobra_bringup"

setup(
    name=package_name,
    version="0.1.0",
    packages=find_packages(exclude=["test"]),
    data_files=[
        ("share/ament_index/resource_index/packages", ["resource/" + package_name]),
        ("share/" + package_name, ["package.xml"]),
    ],
    install_requires=["setuptools"],
    extras_require={"test": ["pytest"]},
    zip_safe=True,
    maintainer="COBRA navigation team",
    maintainer_email="cobra-nav@example.org",
    description="The whole stack brought up: run_stack's supervisor, observer, recorder and run folder, "
                "goal choice, the in-process stack of the evaluation, the evaluation and the benchmarks.",
    license="Apache-2.0",
)
