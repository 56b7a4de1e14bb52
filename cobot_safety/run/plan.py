"""Everything a run needs, decided before any node starts (what run_graph makes of its command line).

One typed value instead of options plus a loose dict, so that the hosts and
the summary read what they need by name, and a bad configuration is refused
before the run, not halfway through it.  The scenario is kept by name: the
twin's scenario type stays on the twin's side of the dependency line.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from enum import StrEnum
from typing import TYPE_CHECKING

from cobot_safety.interface.topics import InterfaceMap
from cobot_safety.run.faults import Fault, FaultKind
from cobot_safety.run.graph import GraphOptions

if TYPE_CHECKING:
    from cobot_safety.verify.run import VerifyPlan


class Engine(StrEnum):
    """Which host runs the nodes; the value is how --engine spells it."""

    PROCESSES = "processes"  # one process per node, over DDS: the real deployment's shape
    COMPOSE = "compose"  # every node in this one process, on one executor, over DDS
    DIRECT = "direct"  # every node in this one process, in memory: no DDS, no executor (volume)

    @property
    def one_process(self) -> bool:
        return self is not Engine.PROCESSES

    @property
    def over_dds(self) -> bool:
        return self is not Engine.DIRECT


@dataclass(frozen=True)
class RunPlan:
    graph: GraphOptions  # the nodes and their arguments
    topics: InterfaceMap  # the topic names the bag holds (the run's remaps applied)
    scenario: str  # the scenario's name, as the summary shows it
    faults: tuple[Fault, ...] = ()
    checker: VerifyPlan | None = None  # --verify: the properties to check the bag against
    engine: Engine = Engine.PROCESSES
    remaps: tuple[str, ...] = ()  # FROM:=TO, for every node
    discovery_timeout_s: float = 30.0
    stamp_skew_limit: float = field(kw_only=True)  # config/nodes.yaml recording: the summary's skewed stamps [s]

    @property
    def kills(self) -> list[Fault]:
        """The faults that end a node, in the order they come (a host must watch sim time for them)."""
        return sorted((f for f in self.faults if f.kind is FaultKind.KILL), key=lambda f: f.at)
