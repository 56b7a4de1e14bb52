"""Separate processes: the clock holds before the step at which a kill fault is due.

Composed and direct, a kill fault ends its node at the start of the first step
whose sim time has reached the fault's time, before any member runs that step.
In separate processes the kill is a SIGKILL from the runner, which follows the
run from outside: the lockstep would run on while the runner notices the time
and the signal travels, and the kill would land some steps late (8.0 to 8.3 s
for a fault at 8 s), so every message after it could differ.  Told the kill
times, the clock instead stops before that step and says so (HOLD); the runner
kills, waits until the process is gone, names the members it killed (KILLED)
and lets the step begin (RESUME).  The killed members leave the run at that
step, as they do composed, and the streams are the same.

Pure bookkeeping, no ROS: the clock core asks it and the clock node feeds it.
"""

from __future__ import annotations

from dataclasses import dataclass, field

HOLD_TIMEOUT_S = 30.0  # wall seconds a hold may last before the run fails: the runner never answered


@dataclass
class KillHolds:
    times: list[float]  # the kill faults' sim times not yet reached, ascending
    timeout_s: float = HOLD_TIMEOUT_S
    held_step: int | None = None  # the step the clock waits before
    since: float = 0.0  # wall time the hold began
    killed: list[str] = field(default_factory=list)  # members the runner killed during this hold

    def __post_init__(self) -> None:
        self.times = sorted(self.times)

    def due(self, step_time_s: float) -> bool:
        """Whether a kill is due at the start of a step at this sim time (the composed host's test)."""
        return bool(self.times) and step_time_s >= self.times[0]

    def hold(self, step: int, now: float) -> bool:
        """Begin holding before ``step``; False if the clock already holds there."""
        if self.held_step == step:
            return False
        self.held_step, self.since, self.killed = step, now, []
        return True

    def overdue(self, now: float) -> bool:
        return self.held_step is not None and now - self.since > self.timeout_s

    def resume(self, step: int, step_time_s: float) -> list[str]:
        """The runner is done with the hold before ``step``: the members it killed (to be dropped).
        A RESUME for another step (a late duplicate) changes nothing."""
        if self.held_step != step:
            return []
        killed, self.killed, self.held_step = self.killed, [], None
        self.times = [t for t in self.times if not step_time_s >= t]
        return killed
