"""wait_for_discovery while a kill fault is due: the killer is asked at every look, and the node it
killed is neither a failure nor still expected (the nodes may have begun the run, and the clock
may hold for an early kill, before this process's view of the graph shows them all)."""

from __future__ import annotations

import time
from dataclasses import dataclass, field

from cobot_safety.launch.discovery import Discovery, wait_for_discovery
from cobot_safety.launch.result import LaunchOptions
from cobot_safety.launch.signals import Stop


@dataclass
class _Spec:
    fully_qualified_ros_name: str


@dataclass
class _Child:
    """Shaped like launch.children.ChildProcess, as far as discovery reads it."""

    name: str
    spec: _Spec = field(init=False)
    code: int | None = None
    pid: int = 4242

    def __post_init__(self) -> None:
        self.spec = _Spec(f"/{self.name}")

    def poll(self) -> int | None:
        return self.code


class _Probe:
    """A view of the graph that is slow to show the scanner: it is killed before this view shows it."""

    def __init__(self, children: list[_Child]) -> None:
        self.children = children

    def visible_nodes(self) -> set[str]:
        return {c.spec.fully_qualified_ros_name for c in self.children if c.code is None and c.name != "laser_scanner"}

    def close(self) -> None:
        pass


def test_a_kill_during_discovery_is_done_then_and_tolerated() -> None:
    children = [_Child("clock"), _Child("laser_scanner"), _Child("snooper")]
    killed: set[str] = set()
    looks: list[int] = []

    def kill_when_due(kids: list[_Child]) -> None:
        looks.append(len(looks))
        if len(looks) == 2 and not killed:  # the clock holds for the fault
            killed.add("laser_scanner")
            kids[1].code = -9

    found = wait_for_discovery(children, _Probe(children), LaunchOptions(discovery_timeout_s=5, poll_interval_s=0.01),
                               Stop(), time.monotonic(), on_poll=kill_when_due, tolerated=killed)
    assert found.state is Discovery.OK, found.detail
    assert len(looks) == 2 and killed == {"laser_scanner"}
    # without the kill's tolerance the same view never completes
    children[1].code = None
    found = wait_for_discovery(children, _Probe(children), LaunchOptions(discovery_timeout_s=0.1, poll_interval_s=0.01),
                               Stop(), time.monotonic())
    assert found.state is Discovery.TIMEOUT and found.blamed == ["laser_scanner"]


def test_an_untolerated_death_during_discovery_is_still_a_failure() -> None:
    children = [_Child("clock"), _Child("laser_scanner", code=1)]
    found = wait_for_discovery(children, _Probe(children), LaunchOptions(discovery_timeout_s=5, poll_interval_s=0.01),
                               Stop(), time.monotonic())
    assert found.state is Discovery.FAILED and found.blamed == ["laser_scanner"]
