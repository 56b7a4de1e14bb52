"""Installs cobot_safety and cobot_twin (ament_python layout).

install_requires is read from requirements.txt, the one place where the
dependency versions are pinned; the Makefile installs the same file. The
cobot_msgs interfaces are not a pip dependency: `make setup` builds them from
msg_defs/ with cmake into the same prefix.
"""

from pathlib import Path

from setuptools import find_packages, setup

HERE = Path(__file__).resolve().parent
PACKAGE = "cobot_safety"


def config_files() -> list[tuple[str, list[str]]]:
    """Every file under config/, for share/cobot_safety/config/<same folders>."""
    groups: dict[str, list[str]] = {}
    for path in sorted((HERE / "config").rglob("*")):
        if path.is_file():
            rel = path.relative_to(HERE)
            groups.setdefault(str(Path("share", PACKAGE, rel.parent)), []).append(str(rel))
    return list(groups.items())


def pinned_requirements() -> list[str]:
    """The requirement lines of requirements.txt, without comments, and
    without setuptools, which is needed to build this package, not to run it."""
    lines = (HERE / "requirements.txt").read_text().splitlines()
    reqs = [line.split("#", 1)[0].strip() for line in lines]
    return [r for r in reqs if r and not r.lower().startswith("setuptools")]


setup(
    name=PACKAGE,
    version="0.1.0",
    description="Verified optimal safety controllers for a human-robot collaboration cell, on ROS 2",
    packages=find_packages(
        include=["cobot_safety", "cobot_safety.*", "cobot_twin", "cobot_twin.*"]
    ),
    include_package_data=True,
    package_data={"": ["*.yaml", "*.urdf", "*.json", "*.pm", "*.props"]},
    # ament_python conventions: the package marker in the ament index and the
    # manifest in share/, so ament_index_python finds the package.
    data_files=[
        ("share/ament_index/resource_index/packages", ["resource/" + PACKAGE]),
        ("share/" + PACKAGE, ["package.xml"]),
        *config_files(),
    ],
    python_requires="==3.11.*",
    install_requires=pinned_requirements(),
    zip_safe=False,
    entry_points={
        "console_scripts": [
            "cobot-launch = cobot_safety.launch.cli:main",
            "cobot-run-graph = cobot_safety.run_graph:main",
            "cobot-deploy = cobot_safety.deploy.cli:main",
            "cobot-synthesis = cobot_safety.synthesis.__main__:main",
            "cobot-clock = cobot_safety.sim.clock_node:main",
            "cobot-robot-twin = cobot_twin.nodes.robot_node:main",
            "cobot-welder-twin = cobot_twin.nodes.welder_node:main",
            "cobot-operator-twin = cobot_twin.nodes.operator_node:main",
            "cobot-laser-scanner-twin = cobot_twin.nodes.laser_scanner:main",
            "cobot-light-barrier-twin = cobot_twin.nodes.light_barrier:main",
            "cobot-range-classifier = cobot_safety.perception.node:main",
            "cobot-safety-controller = cobot_safety.controller.node:main",
            "cobot-process-controller = cobot_twin.nodes.process_node:main",
            "cobot-snooper = cobot_safety.record.snooper:main",
            "cobot-verify = cobot_safety.verify.__main__:main",
            "cobot-monitor = cobot_safety.monitor.__main__:main",
            "cobot-monitor-node = cobot_safety.monitor.node:main",
        ],
    },
)
