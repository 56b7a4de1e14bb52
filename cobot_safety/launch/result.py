"""What a launch is bounded by and what it reports: the options, each child's end, the result.

Kept apart from the supervising loop so that a caller (run_graph's
separate-process host, cobot-launch) reads the result types without the
process handling, and the exit codes have one home.
"""

from __future__ import annotations

import signal
from dataclasses import dataclass, field
from enum import StrEnum

from cobot_safety.launch.children import describe_returncode
from cobot_safety.sim.spin import EXIT_TEARDOWN_HUNG

EXIT_OK = 0
EXIT_NODE_FAILED = 1
EXIT_DISCOVERY_TIMEOUT = 3

# Exit statuses that count as a clean stop once we asked a node to stop.
CLEAN_STOP_CODES = {0, -signal.SIGINT, -signal.SIGTERM, 128 + signal.SIGINT, 128 + signal.SIGTERM}


class StopCause(StrEnum):
    """What ended a child: itself, or the last signal the launcher sent it (the log prints the value)."""

    ITSELF = "itself"
    SIGINT = "SIGINT"
    SIGTERM = "SIGTERM"
    SIGUSR1 = "SIGUSR1"  # the stack dump just before SIGKILL
    SIGKILL = "SIGKILL"


@dataclass(frozen=True)
class LaunchOptions:
    """Bounds of a launch. Every wait is bounded; none of them sleeps blindly."""

    discovery_timeout_s: float = 20.0
    duration_s: float | None = None  # None: run until a signal or a node ends
    sigint_timeout_s: float = 5.0
    sigterm_timeout_s: float = 3.0
    poll_interval_s: float = 0.05
    # The node whose clean exit ends the run (the lockstep clock); the others may then
    # exit on their own too.  None: any exit ends the run as a failure.
    lead: str | None = None
    # The nodes whose end, unasked, ends the launch (the lead always is one).  Any other
    # node that ends so leaves the launch (a Departure) and the others go on, because the
    # run they take part in is built to go on without it; the launch still fails at its
    # end.  None: every node is essential.
    essential: frozenset[str] | None = None

    def __post_init__(self) -> None:
        for name in (
            "discovery_timeout_s",
            "sigint_timeout_s",
            "sigterm_timeout_s",
            "poll_interval_s",
        ):
            value = getattr(self, name)
            if not value > 0:
                raise ValueError(f"expected {name} > 0, found {value}")
        if self.duration_s is not None and not self.duration_s >= 0:
            raise ValueError(f"expected duration_s >= 0 or None, found {self.duration_s}")

    def may_leave(self, name: str) -> bool:
        """A node whose unasked end the launch survives."""
        return self.essential is not None and name not in self.essential and name != self.lead

    @property
    def shutdown_bound_s(self) -> float:
        """Longest a shutdown can take: SIGINT wait, SIGTERM wait, SIGKILL reap."""
        return self.sigint_timeout_s + self.sigterm_timeout_s + 2.0


@dataclass(frozen=True)
class ChildOutcome:
    """How one child ended."""

    name: str
    pid: int
    returncode: int | None
    stopped_by: StopCause

    @property
    def how(self) -> str:
        if self.returncode is None:
            return "still running after SIGKILL"
        if self.returncode == EXIT_TEARDOWN_HUNG:
            return "teardown hung after a complete run"
        return describe_returncode(self.returncode)


@dataclass(frozen=True)
class Departure:
    """A node that ended unasked while the launch went on without it (LaunchOptions.essential)."""

    name: str
    pid: int
    returncode: int
    after_s: float  # wall seconds from the launch's start

    @property
    def how(self) -> str:
        return describe_returncode(self.returncode)


@dataclass
class LaunchResult:
    """What happened, for the caller to print or act on."""

    exit_code: int
    reason: str
    domain_id: int
    discovery_s: float | None = None
    outcomes: list[ChildOutcome] = field(default_factory=list)
    failed_nodes: list[str] = field(default_factory=list)
    departed: list[Departure] = field(default_factory=list)  # in the order they ended
    # nodes whose part of the run was complete but whose teardown hung (they ended by
    # EXIT_TEARDOWN_HUNG, or were killed); reported, not a failure
    teardown_hangs: list[str] = field(default_factory=list)

    @property
    def ok(self) -> bool:
        return self.exit_code == EXIT_OK


