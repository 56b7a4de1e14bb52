"""What the lockstep clock knows and says: its states, its settings, and the actions its core returns.

The core (cobot_safety.sim.clock_core) decides; the hosts around it (the clock
node over DDS, the direct clock in memory) turn these actions into messages.
"""

from __future__ import annotations

from dataclasses import dataclass
from enum import StrEnum

from cobot_safety.sim.protocol import Phase, Plan

GONE = "its node is gone from the ROS graph"  # why a member that disappeared (or was killed) left the run


class ClockState(StrEnum):
    """Where the lockstep run is (str-valued, so that a log line shows the plain name)."""

    COLLECT = "collect"  # waiting for every member's declaration
    MATCH = "match"  # waiting until every member's endpoints are matched
    RUN = "run"  # stepping, phase by phase (live: the members run on their own)
    HALT = "halt"  # live: waiting for the final counts of every member but the recorders
    STOP = "stop"  # waiting for the members' last acknowledgements
    DONE = "done"  # finished; nothing more happens


@dataclass(frozen=True)
class ClockSettings:
    members: tuple[str, ...]  # every member that must declare itself
    step_s: float = 0.1
    rate: float = 0.0  # simulated seconds per wall second; 0: as fast as possible
    sim_limit_s: float = 120.0
    linger_s: float = 0.0  # simulated time to run on after a stop was requested
    declare_timeout_s: float = 30.0
    match_timeout_s: float = 30.0
    stop_timeout_s: float = 20.0
    live: bool = False  # lead a live run: no steps; sim_limit_s and linger_s are wall seconds
    hold_at: tuple[float, ...] = ()  # separate processes: the kill faults' sim times (sim.kill_holds)

    def __post_init__(self) -> None:
        if not self.step_s > 0:
            raise ValueError(f"expected a step > 0 s, found {self.step_s}")
        if not self.rate >= 0:
            raise ValueError(f"expected a rate >= 0 (0: as fast as possible), found {self.rate}")
        if not self.sim_limit_s > 0:
            raise ValueError(f"expected a sim-time limit > 0 s, found {self.sim_limit_s}")
        if not self.members:
            raise ValueError("expected at least one member, found none")


@dataclass(frozen=True)
class SendMatch:
    plan: Plan


@dataclass(frozen=True)
class SendStep:
    step: int
    phase: Phase
    stamp_s: float
    totals: dict[str, int]
    first_phase: bool  # the clock publishes /clock with the first phase of a step


@dataclass(frozen=True)
class SendStop:
    totals: dict[str, int]


@dataclass(frozen=True)
class SendStart:
    """Live: every endpoint is matched; the members begin."""


@dataclass(frozen=True)
class SendHalt:
    """Live: every member but the recorders stops publishing and reports its final counts."""


@dataclass(frozen=True)
class SendHold:
    """Separate processes: a kill fault is due at this step; it begins on the runner's RESUME."""

    step: int
    stamp_s: float


@dataclass(frozen=True)
class Finished:
    ok: bool
    reason: str


Action = SendMatch | SendStep | SendStop | SendStart | SendHalt | SendHold | Finished
