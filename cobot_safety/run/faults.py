"""Fault injection for runs: kill a node, or silence a sensor, at a sim time.

``kill:NODE@T`` ends the node at sim time T (its process gets SIGKILL; composed,
the node is destroyed); ``silence:NODE@T`` makes a sensor node stop publishing
at T while it runs on.  Where a kill lands in separate processes, and how it
lands at the same step as in one process: cobot_safety.run.kill_link.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from enum import StrEnum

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
