"""Waiting for the children to appear in the ROS graph, and telling a failed child from a missing one.

Discovery is the launch's first bounded wait: a node that crashes meanwhile
is reported as crashed (with its exit status), not as missing, so that the
cause shows in the first line of the failure.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass, field
from enum import Enum
from typing import Protocol

from cobot_safety.launch.children import ChildProcess, describe_returncode
from cobot_safety.launch.result import LaunchOptions
from cobot_safety.launch.signals import Stop
from cobot_safety.sim.spin import EXIT_TEARDOWN_HUNG


class GraphProbe(Protocol):
    """What the supervisor needs from the ROS graph: the nodes it can see."""

    def visible_nodes(self) -> set[str]: ...

    def close(self) -> None: ...


class Discovery(Enum):
    OK = "ok"
    FAILED = "failed"  # a child ended meanwhile
    SIGNAL = "signal"  # the launcher was told to stop
    TIMEOUT = "timeout"


@dataclass(frozen=True)
class Discovered:
    state: Discovery
    seconds: float
    detail: str = ""
    blamed: list[str] = field(default_factory=list)  # the nodes to blame


def first_failure(children: list[ChildProcess], tolerated: set[str] | frozenset[str] = frozenset(),
                  lead: str | None = None) -> tuple[ChildProcess, int] | None:
    """A child that ended although nobody asked it to stop.  With a lead, a clean exit
    of another child is not a failure (it finished its part, and may have hung in its
    teardown after it); a tolerated child (one a fault injection killed) may end in any way."""
    for child in children:
        code = child.poll()
        if code is None or child.name in tolerated:
            continue
        if lead is not None and code in (0, EXIT_TEARDOWN_HUNG) and child.name != lead:
            continue
        return child, code
    return None


def failure_reason(child: ChildProcess, code: int) -> str:
    verb = "exited early" if code == 0 else "crashed"
    return f"node {child.name!r} {verb} ({describe_returncode(code)}, pid {child.pid})"


def wait_for_discovery(
    children: list[ChildProcess],
    probe: GraphProbe,
    options: LaunchOptions,
    stop: Stop,
    start: float,
    on_poll: Callable[[list[ChildProcess]], None] | None = None,
    tolerated: set[str] | frozenset[str] = frozenset(),
) -> Discovered:
    """Poll the graph until every expected node is visible, a child fails, a signal
    comes or the discovery timeout passes.  ``on_poll`` is called at every look: the
    nodes may have found each other and begun before this process's view of the graph
    shows them all (run_graph's kill faults are due in sim time, whatever this view).
    A ``tolerated`` child (one such a fault killed) is neither a failure nor expected."""
    expected = {
        c.spec.fully_qualified_ros_name: c.name
        for c in children
        if c.spec.fully_qualified_ros_name is not None
    }
    deadline = start + options.discovery_timeout_s
    seen: set[str] = set()
    while True:
        if stop.first is not None:
            return Discovered(Discovery.SIGNAL, time.monotonic() - start)
        if on_poll is not None:
            on_poll(children)
        failure = first_failure(children, tolerated)
        if failure is not None:
            return Discovered(Discovery.FAILED, time.monotonic() - start, failure_reason(*failure), [failure[0].name])
        seen = probe.visible_nodes()
        missing = sorted(name for name in set(expected) - seen if expected[name] not in tolerated)
        if not missing:
            return Discovered(Discovery.OK, time.monotonic() - start)
        if time.monotonic() >= deadline:
            others = sorted(seen - set(expected))
            detail = (
                f"nodes did not appear in the ROS graph within {options.discovery_timeout_s:g} s "
                "of their start: "
                f"expected {', '.join(missing)} "
                f"(node {', '.join(repr(expected[m]) for m in missing)}), "
                f"found {', '.join(sorted(set(expected) & seen) + others) or 'none'}"
            )
            return Discovered(Discovery.TIMEOUT, time.monotonic() - start, detail, [expected[m] for m in missing])
        stop.event.wait(options.poll_interval_s)
