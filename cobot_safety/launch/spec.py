"""What to launch: one NodeSpec per child process."""

from __future__ import annotations

import re
import sys
from dataclasses import dataclass, field

_NAME = re.compile(r"^[A-Za-z][A-Za-z0-9_]*$")
_MODULE = re.compile(r"^[A-Za-z_][A-Za-z0-9_]*(\.[A-Za-z_][A-Za-z0-9_]*)*$")


class SpecError(ValueError):
    """A launch specification that cannot be run, with what was expected."""


@dataclass(frozen=True)
class NodeSpec:
    """One child process and the ROS node it is expected to bring up.

    name labels the process in logs and errors. ros_name is the node name the
    launcher waits for in the graph (fully qualified or relative to "/");
    None means the child is not a ROS node and is not waited for.
    """

    name: str
    argv: tuple[str, ...]
    ros_name: str | None = None
    env: tuple[tuple[str, str], ...] = field(default=())

    def __post_init__(self) -> None:
        if not _NAME.match(self.name):
            raise SpecError(
                "expected a node label of letters, digits and '_' starting with a letter, "
                f"found {self.name!r}"
            )
        if not self.argv:
            raise SpecError(f"expected a command for node {self.name!r}, found an empty argv")
        if self.ros_name is not None and not self.ros_name.strip("/"):
            raise SpecError(f"expected a ROS node name for {self.name!r}, found {self.ros_name!r}")

    @property
    def fully_qualified_ros_name(self) -> str | None:
        """ros_name with a leading '/', as the graph reports it."""
        if self.ros_name is None:
            return None
        return self.ros_name if self.ros_name.startswith("/") else "/" + self.ros_name


def module_node(name: str, module: str, *args: str, env: dict[str, str] | None = None) -> NodeSpec:
    """A node run as `python -m module args`, with this interpreter, and its ROS
    node name remapped to `name` so that several instances can coexist."""
    if not _MODULE.match(module):
        raise SpecError(f"expected a dotted Python module name for {name!r}, found {module!r}")
    argv = (sys.executable, "-m", module, *args, "--ros-args", "-r", f"__node:={name}")
    return NodeSpec(name=name, argv=argv, ros_name=name, env=tuple(sorted((env or {}).items())))


def check_unique(specs: list[NodeSpec]) -> None:
    """Two children with one label, or one ROS name, would be indistinguishable."""
    seen: set[str] = set()
    seen_ros: set[str] = set()
    for spec in specs:
        if spec.name in seen:
            raise SpecError(f"expected unique node labels, found {spec.name!r} twice")
        seen.add(spec.name)
        ros = spec.fully_qualified_ros_name
        if ros is not None:
            if ros in seen_ros:
                raise SpecError(f"expected unique ROS node names, found {ros!r} twice")
            seen_ros.add(ros)
    if not specs:
        raise SpecError("expected at least one node to launch, found none")
