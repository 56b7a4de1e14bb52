"""The direct clock: the pure lockstep clock (sim.clock_core) driving direct hosts in memory.

The same state machine as the clock node decides every step, the linger,
the sim-time limit, the stop on a completed cycle and the stop itself; this
driver only does what DDS does around it: publishes /clock with the first
phase of every step, runs the phase's members (in name order) and hands
their counts back as DONE, delivers the phase's messages, and at STOP gives
every member what arrived after its last turn with the totals.

When a message is seen.  Members of one phase do not see each other's
messages of that phase (nor their own) until the next step: the bus
delivers a phase's messages when the phase is over.  That is the lockstep
protocol's rule (a member runs once it has what was published *before* its
phase started), and it matters, because same-phase links exist: the robot
and the welder (MACHINES) read each other's workpieces and the robot's
region, the operators (HUMANS) each other's workpieces.  Over DDS such a
message could in principle arrive before the reader's turn; in practice the
phase's start reaches every member before any of them has published, and the
composed and the separate hosts record the same stream, which is this one.
/clock is delivered before the first phase runs, as the clock node publishes
it before the step.

The process controller's status goes to the clock over the bus as well; a
completed cycle requests the stop, at the sim time it was published in.
"""

from __future__ import annotations

import argparse
import time
from collections.abc import Callable
from typing import Any

from cobot_msgs.msg import ProcessStatus
from rclpy.serialization import deserialize_message
from rosgraph_msgs.msg import Clock

from cobot_safety.sim.clock_core import ClockCore
from cobot_safety.sim.clock_summary import clock_summary, with_clock
from cobot_safety.sim.clock_terms import (
    GONE,
    ClockSettings,
    Finished,
    SendMatch,
    SendStep,
    SendStop,
)
from cobot_safety.sim.direct import DirectHost
from cobot_safety.sim.direct_bus import BusSubscription, MemoryBus, MemoryPublisher
from cobot_safety.sim.host_base import CountingPublisher
from cobot_safety.sim.protocol import CLOCK_TOPIC
from cobot_safety.sim.wire import to_time_msg

IDLE_S = 0.001  # nothing to do (a paced run waits for its wall time): look again this much later


class DirectClock:
    """Runs ``hosts`` (name -> DirectHost) on ``bus`` with the clock node's ``args``.

    ``on_step`` is called when a new step has begun (its /clock is out, no member has run):
    a kill fault takes effect there.  ``on_crash`` is told of a member whose core raised; the
    member is out of the run by then (the bus forgot it, the clock dropped it)."""

    def __init__(self, args: argparse.Namespace, bus: MemoryBus, hosts: dict[str, DirectHost],
                 name: str = "clock") -> None:
        members = tuple(m for m in args.members.split(",") if m)
        if args.live:
            raise ValueError("the direct clock runs lockstep only: expected no --live")
        self.name = name
        self.core = ClockCore(ClockSettings(members, args.step, args.rate, args.sim_limit, args.linger))
        self.bus = bus
        self.hosts = dict(hosts)
        self._clock = CountingPublisher(MemoryPublisher(bus, name, Clock, CLOCK_TOPIC))
        if args.until_cycle:
            status = bus.resolve(args.process_status, name)
            bus.subscribe(BusSubscription(name, status, self._on_status))
        self.finished: Finished | None = None
        self.on_step: Callable[[], None] = lambda: None
        self.on_crash: Callable[[str, DirectHost], None] = lambda name, host: None
        self.phase_walls: dict[str, list[float]] = {}
        self._current: SendStep | None = None
        self._phase_started = 0.0
        self.run_wall_started: float | None = None
        self.run_wall_ended: float | None = None

    def _on_status(self, data: bytes) -> None:
        msg = deserialize_message(data, ProcessStatus)
        if msg.cycle_completed:
            self.core.request_stop(f"production cycle {msg.cycles_completed} completed at {self.core.sim_time_s:.2f} s")

    # ------------------------------------------------------------ members
    def leave(self, name: str, reason: str = GONE) -> DirectHost | None:
        """Take a member out of the run (killed, crashed): the bus forgets it, the clock drops it."""
        host = self.hosts.pop(name, None)
        if host is not None:
            self.bus.leave(name)
            self.core.drop(name, reason)
        return host

    def _call(self, host: DirectHost, method: Callable[..., Any], *args: Any) -> Any:
        """A guarded call into a member; a core that raises leaves the run."""
        result = host.guarded(method)(*args)
        if host.crash is not None:
            self.leave(host.name)
            self.on_crash(host.name, host)
            return None
        return result

    # ------------------------------------------------------------ the run
    def run(self, stopped: Callable[[], bool]) -> None:
        """Until the clock is finished or ``stopped()``."""
        for host in list(self.hosts.values()):
            self.core.declare(host.declaration())
        while self.finished is None and not stopped():
            actions = self.core.poll(time.monotonic())
            if not actions:
                time.sleep(IDLE_S)  # pacing (--rate), or a timeout running out
            for action in actions:
                self._act(action)

    def _act(self, action: Any) -> None:
        now = time.monotonic()
        if isinstance(action, SendMatch):
            types = action.plan.topic_types()
            topics = [(t, k, action.plan.publishers(t)) for t, k in types.items()]
            for name in sorted(self.hosts):
                host = self.hosts[name]
                self._call(host, host.match, topics)
                if name in self.hosts:
                    self.core.matched(name)
        elif isinstance(action, SendStep):
            if self._current is not None:
                self.phase_walls.setdefault(self._current.phase.name, []).append(now - self._phase_started)
            self._current, self._phase_started = action, now
            if self.run_wall_started is None:
                self.run_wall_started = now
            if action.first_phase:
                self._clock.publish(Clock(clock=to_time_msg(action.stamp_s)))
                self.bus.deliver()
                self.on_step()
            self._run_phase(action)
        elif isinstance(action, SendStop):
            self.run_wall_ended = now
            totals = with_clock(action.totals, self._clock.count)
            for name in sorted(self.hosts):
                host = self.hosts[name]
                counts = self._call(host, host.stop, totals)
                if counts is not None:
                    self.core.stopped(name, counts)
        elif isinstance(action, Finished):
            self.finished = action

    def _run_phase(self, action: SendStep) -> None:
        totals = with_clock(action.totals, self._clock.count)
        for name in sorted(self.core.live_members(action.phase)):
            host = self.hosts.get(name)
            if host is None:
                continue
            host.expect(totals)
            counts = self._call(host, host.run, action.step, action.stamp_s)
            if counts is not None:
                self.core.done(name, action.step, int(action.phase), counts)
        self.bus.deliver()

    def summary(self) -> dict[str, Any]:
        """The clock node's summary, key for key (sim.clock_summary)."""
        return clock_summary(self.name, self.core, self.finished, self._clock.count, self.run_wall_started,
                             self.run_wall_ended, self.phase_walls)
