"""The lockstep protocol of the twin: pure bookkeeping, no ROS.

The twin runs in steps of fixed simulated time.  Each step has phases, in the
order the world works: the people move, then the machines, then the sensors
sample, the perception classifies, the controllers decide, the adapters turn
their decisions into the devices' calls, and the recorder writes.  A member node belongs to one phase.  The clock starts a phase only
when every member of the previous one has acknowledged it, and it tells the
members of the phase how many messages members have published so far on
every topic.  A member runs its phase only once it has received that many on
each topic it reads.  So a message published in one phase is seen in every
later phase of the same step, nothing is ever lost or late, and the order of
events does not depend on how fast DDS delivers: a run is reproducible.

Commands decided in the control phase of step k act in step k+1: the
machines take them up then (an adapter's calls, made in the actuate phase of
step k, too).  Nodes that are not members (a real device, a
tool) publish whenever they like; members take their messages at their next
phase.
"""

from __future__ import annotations

from collections import Counter
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field
from enum import IntEnum


class Phase(IntEnum):
    HUMANS = 0
    MACHINES = 1
    SENSORS = 2
    PERCEPTION = 3
    CONTROL = 4
    ACTUATE = 5  # adapters that turn the controllers' commands into a device's calls (ur_adapter)
    RECORD = 6


CONTROL_TOPIC = "/twin/control"  # clock -> members: MATCH and STOP
ACK_TOPIC = "/twin/ack"  # members -> clock: DECLARE, MATCHED, DONE, STOPPED; the runner -> clock: KILLED, RESUME
HOLD_TOPIC = "/twin/hold"  # clock -> the runner of separate processes: HOLD (a kill fault is due)
CLOCK_TOPIC = "/clock"
EVERYTHING = "*"  # a subscription list of just this: every topic any member publishes


def step_topic(phase: Phase) -> str:
    """The topic on which the clock starts one phase (one topic per phase, so a member
    hears only its own phase)."""
    return f"/twin/step/{phase.name.lower()}"


@dataclass(frozen=True)
class Declaration:
    """What a member says about itself before the run."""

    member: str
    phase: Phase
    publishes: dict[str, str]  # topic -> type
    subscribes: tuple[str, ...]

    @property
    def records_everything(self) -> bool:
        return self.subscribes == (EVERYTHING,)


@dataclass(frozen=True)
class Plan:
    """The run as the declarations describe it: who is in which phase, who talks to whom."""

    declarations: dict[str, Declaration]

    @property
    def phases(self) -> list[Phase]:
        return sorted({d.phase for d in self.declarations.values()})

    def members_of(self, phase: Phase) -> list[str]:
        return sorted(m for m, d in self.declarations.items() if d.phase == phase)

    def topic_types(self) -> dict[str, str]:
        types: dict[str, str] = {}
        for d in self.declarations.values():
            types.update(d.publishes)
        return dict(sorted(types.items()))

    def subscribers(self, topic: str) -> int:
        return sum(1 for d in self.declarations.values() if topic in d.subscribes or d.records_everything)

    def publishers(self, topic: str) -> int:
        return sum(1 for d in self.declarations.values() if topic in d.publishes)

    def conflicts(self) -> list[str]:
        """Topics declared with two different types."""
        seen: dict[str, tuple[str, str]] = {}
        problems = []
        for d in self.declarations.values():
            for topic, kind in d.publishes.items():
                if topic in seen and seen[topic][0] != kind:
                    problems.append(f"{topic}: {seen[topic][1]} publishes {seen[topic][0]}, {d.member} publishes {kind}")
                seen.setdefault(topic, (kind, d.member))
        return problems


@dataclass
class Counts:
    """Messages published by members, per topic, cumulative; the members' acks report them.
    The sum over the members is kept as they report: the clock asks for it every phase."""

    by_member: dict[str, dict[str, int]] = field(default_factory=dict)
    _total: dict[str, int] = field(default_factory=dict, repr=False, compare=False)

    def report(self, member: str, counts: Mapping[str, int]) -> None:
        """A member's cumulative counts; counts never go back (acks can be re-delivered)."""
        mine = self.by_member.setdefault(member, {})
        for topic, n in counts.items():
            old = mine.get(topic, 0)
            mine[topic] = new = max(old, int(n))
            self._total[topic] = self._total.get(topic, 0) + new - old

    def totals(self) -> dict[str, int]:
        return dict(sorted(self._total.items()))


@dataclass
class InputGate:
    """A member's view: how many messages it must have received before it may run."""

    received: Counter[str] = field(default_factory=Counter)
    expected: dict[str, int] = field(default_factory=dict)

    def arrived(self, topic: str) -> None:
        self.received[topic] += 1

    def expect(self, totals: Mapping[str, int], topics: Iterable[str]) -> None:
        wanted = set(topics)
        self.expected = {t: n for t, n in totals.items() if t in wanted}

    def missing(self) -> dict[str, int]:
        """Topic -> messages still in flight (empty: the member may run)."""
        return {t: n - self.received[t] for t, n in self.expected.items() if self.received[t] < n}
