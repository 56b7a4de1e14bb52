"""The runner's side of a kill in separate processes: at the clock's HOLD it kills what is due,
waits until the process has gone, and only then answers KILLED and RESUME (real processes, no ROS)."""

from __future__ import annotations

import subprocess
import sys
import time
from dataclasses import dataclass, field

import pytest

from cobot_safety.run.faults import parse_fault
from cobot_safety.run.kill_link import Killer


@dataclass
class Node:
    """A launched node as the launcher holds it: a process leading its own group."""

    name: str
    process: subprocess.Popen = field(init=False)

    def __post_init__(self) -> None:
        self.process = subprocess.Popen([sys.executable, "-c", "import time; time.sleep(60)"], start_new_session=True)

    @property
    def pid(self) -> int:
        return self.process.pid

    def poll(self) -> int | None:
        return self.process.poll()


@dataclass
class FakeClock:
    """The clock's end of the link: HOLDs it sends, answers it hears (in order)."""

    holds: list[tuple[int, float]] = field(default_factory=list)
    heard: list[tuple[str, str, int]] = field(default_factory=list)

    def take_holds(self) -> list[tuple[int, float]]:
        out, self.holds = self.holds, []
        return out

    def killed(self, member: str, step: int) -> None:
        self.heard.append(("KILLED", member, step))

    def resume(self, step: int) -> None:
        self.heard.append(("RESUME", "", step))


@pytest.fixture
def nodes():
    made = [Node("laser_scanner"), Node("safety_controller"), Node("robot")]
    yield {n.name: n for n in made}
    for n in made:
        n.process.kill()
        n.process.wait()


def poll_until(killer: Killer, children: list, done, timeout_s: float = 10.0) -> None:
    deadline = time.monotonic() + timeout_s
    while not done() and time.monotonic() < deadline:
        killer.poll(children)
        time.sleep(0.01)


def test_at_a_hold_the_due_kills_land_and_the_step_resumes_only_after_the_processes_are_gone(nodes) -> None:
    clock = FakeClock()
    killer = Killer([parse_fault("kill:laser_scanner@8"), parse_fault("kill:safety_controller@8"),
                     parse_fault("silence:robot@1"), parse_fault("kill:robot@20")], clock)
    children = list(nodes.values())
    killer.poll(children)
    assert clock.heard == [] and all(n.poll() is None for n in children)  # no hold, nothing happens
    clock.holds.append((80, 8.0))
    killer.poll(children)
    # the signal is sent at once, but no answer before both have exited
    poll_until(killer, children, lambda: bool(clock.heard))
    assert nodes["laser_scanner"].poll() == nodes["safety_controller"].poll() == -9
    assert clock.heard == [("KILLED", "laser_scanner", 80), ("KILLED", "safety_controller", 80), ("RESUME", "", 80)]
    assert killer.killed == {"laser_scanner", "safety_controller"} and killer.times == {"laser_scanner": 8.0,
                                                                                          "safety_controller": 8.0}
    assert nodes["robot"].poll() is None  # its kill is due later; a silence is not the killer's


def test_a_node_that_is_gone_already_is_not_counted_killed_and_the_step_still_resumes(nodes) -> None:
    clock = FakeClock()
    killer = Killer([parse_fault("kill:robot@2.5")], clock)
    nodes["robot"].process.kill()
    nodes["robot"].process.wait()
    clock.holds.append((25, 2.5))
    killer.poll(list(nodes.values()))
    assert clock.heard == [("RESUME", "", 25)] and killer.killed == set() and killer.times == {}
