"""The lockstep clock as a pure state machine: acknowledgements in, clock messages out.

States: collect the members' declarations, wait until their endpoints are
matched, run the steps phase by phase, stop.  In a live run (``live``) the
same machine leads without stepping: once everything is matched it says
START, the members run on their own clocks, and at the end it says HALT to
every member but the recorders, waits for their final counts, and then STOP
to the recorders with those counts, so that the bag is complete.  The node around it only moves
messages and tells it the wall time; so every rule (pacing, the end of the
run, members that disappear) is tested without ROS.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass, field

from cobot_safety.sim.clock_terms import (
    GONE,
    Action,
    ClockSettings,
    ClockState,
    Finished,
    SendHalt,
    SendHold,
    SendMatch,
    SendStart,
    SendStep,
    SendStop,
)
from cobot_safety.sim.kill_holds import KillHolds
from cobot_safety.sim.protocol import Counts, Declaration, Phase, Plan


@dataclass
class ClockCore:
    settings: ClockSettings
    state: ClockState = ClockState.COLLECT
    declarations: dict[str, Declaration] = field(default_factory=dict)
    counts: Counts = field(default_factory=Counts)
    dropped: dict[str, str] = field(default_factory=dict)  # member -> why
    dropped_at: dict[str, float] = field(default_factory=dict)  # member -> the sim time it left the run
    step: int = 0
    phase_index: int = 0
    waiting_for: set[str] = field(default_factory=set)
    stop_reason: str | None = None
    stop_at_step: int | None = None
    stop_at_wall: float | None = None  # live: when the requested stop takes effect
    now: float = 0.0  # the wall time of the last poll
    started_wall: float | None = None
    run_started_wall: float | None = None
    state_since: float | None = None
    plan: Plan | None = None
    log: list[str] = field(default_factory=list)
    # The clock's own inputs (the process status that ends the run) are complete for these totals.
    inputs_complete: Callable[[Mapping[str, int]], bool] = lambda totals: True
    holds: KillHolds = field(init=False)

    def __post_init__(self) -> None:
        self.holds = KillHolds(list(self.settings.hold_at))

    # ------------------------------------------------------------ inputs
    def declare(self, declaration: Declaration) -> None:
        if declaration.member in self.settings.members and self.state is ClockState.COLLECT:
            self.declarations[declaration.member] = declaration

    def matched(self, member: str) -> None:
        if self.state is ClockState.MATCH:
            self.waiting_for.discard(member)

    def done(self, member: str, step: int, phase: int, counts: dict[str, int]) -> None:
        self.counts.report(member, counts)
        if self.state is ClockState.RUN and step == self.step and self.plan is not None and phase == self.current_phase:
            self.waiting_for.discard(member)

    def stopped(self, member: str, counts: dict[str, int]) -> None:
        self.counts.report(member, counts)
        if self.state in (ClockState.HALT, ClockState.STOP):
            self.waiting_for.discard(member)

    def request_stop(self, reason: str) -> None:
        """End the run after the current step, plus the linger time."""
        if self.stop_reason is None:
            self.stop_reason = reason
            self.stop_at_step = self.step + round(self.settings.linger_s / self.settings.step_s)
            self.stop_at_wall = self.now + self.settings.linger_s

    def drop(self, member: str, reason: str) -> None:
        """A member is gone (its process died or it stopped answering): run on without it."""
        if member in self.dropped or member not in self.settings.members:
            return
        self.dropped[member] = reason
        self.dropped_at[member] = round(self.sim_time_s, 3)
        self.waiting_for.discard(member)
        self.log.append(f"step {self.step}: {member} left the run: {reason}")

    def killed(self, member: str) -> None:
        """The runner killed ``member`` while the clock holds; it leaves the run when the step begins."""
        if self.holds.held_step is not None:
            self.holds.killed.append(member)

    def resume(self, step: int) -> None:
        """The runner is done with the hold before ``step``."""
        step_time = step * self.settings.step_s
        for member in self.holds.resume(step, step_time):
            self.drop(member, GONE)
            self.dropped_at[member] = round(step_time, 3)

    # ------------------------------------------------------------ queries
    @property
    def current_phase(self) -> Phase:
        assert self.plan is not None
        return self.plan.phases[self.phase_index]

    @property
    def sim_time_s(self) -> float:
        """The run's time: sim time; live, wall seconds since START."""
        if self.settings.live:
            return 0.0 if self.run_started_wall is None else self.now - self.run_started_wall
        return self.step * self.settings.step_s

    def live_members(self, phase: Phase | None = None) -> set[str]:
        assert self.plan is not None
        names = self.plan.members_of(phase) if phase is not None else list(self.plan.declarations)
        return {m for m in names if m not in self.dropped}

    # ------------------------------------------------------------ the machine
    def poll(self, now: float) -> list[Action]:
        """Advance as far as the acknowledgements allow."""
        if self.started_wall is None:
            self.started_wall = self.state_since = now
        self.now = now
        out: list[Action] = []
        while True:
            action = self._advance(now)
            if action is None:
                return out
            out.append(action)
            if isinstance(action, Finished):
                self.state = ClockState.DONE
                return out

    def _enter(self, state: ClockState, now: float) -> None:
        self.state, self.state_since = state, now

    def _advance(self, now: float) -> Action | None:
        waited = now - (self.state_since if self.state_since is not None else now)
        if self.state is ClockState.COLLECT:
            missing = sorted(set(self.settings.members) - set(self.declarations) - set(self.dropped))
            if missing:
                if waited > self.settings.declare_timeout_s:
                    return Finished(False, f"members did not declare themselves within {self.settings.declare_timeout_s:g} s: "
                                           + ", ".join(missing))
                return None
            self.plan = Plan(dict(self.declarations))
            conflicts = self.plan.conflicts()
            if conflicts:
                return Finished(False, "members disagree on topic types: " + "; ".join(conflicts))
            self.waiting_for = self.live_members()
            self._enter(ClockState.MATCH, now)
            return SendMatch(self.plan)
        if self.state is ClockState.MATCH:
            if self.waiting_for:
                if waited > self.settings.match_timeout_s:
                    return Finished(False, f"endpoints not matched within {self.settings.match_timeout_s:g} s: "
                                           + ", ".join(sorted(self.waiting_for)))
                return None
            if not self.settings.live and self.holds.due(0.0):
                return self._hold(0, now)
            self._enter(ClockState.RUN, now)
            self.run_started_wall = now
            if self.settings.live:
                return SendStart()
            return self._start_phase(0)
        if self.state is ClockState.RUN and self.settings.live:
            return self._live_run(now)
        if self.state is ClockState.HALT:
            if self.waiting_for and waited <= self.settings.stop_timeout_s:
                return None
            if self.waiting_for:
                self.log.append(f"no final counts from {', '.join(sorted(self.waiting_for))}")
            return self._stop(now, recorders_only=True)
        if self.state is ClockState.RUN:
            if self.waiting_for:
                return None
            assert self.plan is not None
            if self.phase_index + 1 < len(self.plan.phases):
                return self._start_phase(self.phase_index + 1)
            # the step is complete once the clock has seen what it listens to
            if not self.inputs_complete(self.counts.totals()):
                return None
            if self.stop_at_step is not None and self.step >= self.stop_at_step:
                return self._stop(now)
            if (self.step + 1) * self.settings.step_s > self.settings.sim_limit_s + 1e-9:
                self.stop_reason = self.stop_reason or f"sim-time limit of {self.settings.sim_limit_s:g} s"
                return self._stop(now)
            due = self.run_started_wall + (self.step + 1) * self.settings.step_s / self.settings.rate \
                if self.settings.rate > 0 and self.run_started_wall is not None else None
            if due is not None and now < due:
                return None
            if self.holds.due((self.step + 1) * self.settings.step_s):
                return self._hold(self.step + 1, now)
            self.step += 1
            return self._start_phase(0)
        if self.state is ClockState.STOP:
            if self.waiting_for and waited <= self.settings.stop_timeout_s:
                return None
            late = sorted(self.waiting_for)
            reason = self.stop_reason or "stopped"
            if late:
                return Finished(True, f"{reason}; no final acknowledgement from {', '.join(late)}")
            return Finished(True, reason)
        return None

    def _hold(self, step: int, now: float) -> SendHold | Finished | None:
        if self.holds.hold(step, now):
            return SendHold(step, step * self.settings.step_s)
        if self.holds.overdue(now):
            return Finished(False, f"held before {step * self.settings.step_s:g} s sim for a kill fault, "
                                   f"but the runner did not answer within {self.holds.timeout_s:g} s")
        return None

    def _start_phase(self, index: int) -> SendStep:
        assert self.plan is not None
        self.phase_index = index
        phase = self.plan.phases[index]
        self.waiting_for = self.live_members(phase)
        return SendStep(self.step, phase, self.sim_time_s, self.counts.totals(), index == 0)

    def _live_run(self, now: float) -> SendHalt | None:
        if self.stop_at_wall is not None and now >= self.stop_at_wall:
            return self._halt(now)
        if self.sim_time_s > self.settings.sim_limit_s:
            self.stop_reason = self.stop_reason or f"time limit of {self.settings.sim_limit_s:g} s"
            return self._halt(now)
        return None

    def _halt(self, now: float) -> SendHalt:
        assert self.plan is not None
        self.waiting_for = {m for m in self.live_members() if not self.plan.declarations[m].records_everything}
        self._enter(ClockState.HALT, now)
        return SendHalt()

    def _stop(self, now: float, recorders_only: bool = False) -> SendStop:
        assert self.plan is not None
        members = self.live_members()
        self.waiting_for = {m for m in members if self.plan.declarations[m].records_everything} if recorders_only else members
        self._enter(ClockState.STOP, now)
        return SendStop(self.counts.totals())
