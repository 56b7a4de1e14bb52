"""Fault injection for runs: kill a node, or silence a sensor, at a sim time.

``kill:NODE@T`` ends the node at sim time T (its process gets SIGKILL; composed,
the node is destroyed); ``silence:NODE@T`` makes a sensor node stop publishing
at T while it runs on.  Where a kill lands in separate processes, and how it
lands at the same step as in one process: cobot_safety.run.kill_link.
"""

from __future__ import annotations

import re
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from enum import StrEnum

from cobot_safety.run.graph import CLOCK, SENSORS, SNOOPER

FAULT = re.compile(r"^(kill|silence):([A-Za-z][A-Za-z0-9_]*)@([0-9]+(?:\.[0-9]*)?)$")


class FaultKind(StrEnum):
    """The faults --fault knows; the value is how the command line spells it."""

    KILL = "kill"  # the node ends (its process gets SIGKILL; composed, it is destroyed)
    SILENCE = "silence"  # a sensor node runs on but publishes nothing


@dataclass(frozen=True)
class Fault:
    kind: FaultKind
    node: str
    at: float


def parse_fault(text: str) -> Fault:
    m = FAULT.match(text)
    if not m:
        raise ValueError(f"--fault: expected kill:NODE@SECONDS or silence:NODE@SECONDS, found {text!r}")
    return Fault(FaultKind(m.group(1)), m.group(2), float(m.group(3)))


# the nodes no planned kill may end, and why: they are the run's, not the cell's
NOT_KILLABLE = {CLOCK: "it leads the run (end a run with --sim-limit)",
                SNOOPER: "it writes the bag, the run's record (a recorder's death is a kill from outside)"}


def check_faults(faults: Iterable[Fault], names: Sequence[str]) -> None:
    """Every fault names a node of this run that it can act on; ValueError otherwise.  Before this check
    a fault on a node the run lacks did nothing at all, and a silence of a node that is not a sensor
    failed in that node's own argument parser."""
    for fault in faults:
        spelled = f"--fault {fault.kind}:{fault.node}@{fault.at:g}"
        if fault.node not in names:
            cell = ", ".join(n for n in names if n not in NOT_KILLABLE)
            raise ValueError(f"{spelled}: expected a node of this run ({cell}), found {fault.node!r}")
        if fault.kind is FaultKind.KILL and fault.node in NOT_KILLABLE:
            raise ValueError(f"{spelled}: expected a node of the cell, found the {fault.node}: {NOT_KILLABLE[fault.node]}")
        if fault.kind is FaultKind.SILENCE and fault.node not in SENSORS:
            raise ValueError(f"{spelled}: expected a sensor ({', '.join(SENSORS)}), found {fault.node!r}")
