"""Every node of the graph in this one process, in memory (run_graph --engine direct).

The same node cores, the same lockstep clock and the same CDR bytes as the
composed host (cobot_safety.run.compose), without DDS, without an rclpy
context and without an executor: the direct hosts (cobot_safety.sim.direct)
pass the messages on an in-memory bus, and the direct clock
(cobot_safety.sim.direct_clock) runs the phases one member after the other.
The recorded stream equals the composed and the separate hosts' (the tests
and test/benchmarks/bench_engines.py compare them); only the wall time
differs.  No ROS domain is leased.

Faults and crashes end a node where the composed host ends it: a ``kill``
fault when the first step at or after its sim time has begun (its /clock is
out, no member has run it), before the node's turn in it; a core that raises
leaves the run at once (its summary is written, the clock drops it) and the
others go on, but the run fails.  A crash of the snooper ends the run, as
composed.
"""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import Any

from cobot_safety.record.bags import typestore
from cobot_safety.run.compose import finish_node, node_args
from cobot_safety.run.graph import CLOCK, SNOOPER, Node
from cobot_safety.run.outcome import EXIT_FAILED, RunOutcome
from cobot_safety.run.plan import RunPlan
from cobot_safety.sim.crash import crash_report, describe_crash
from cobot_safety.sim.direct import DirectHost
from cobot_safety.sim.direct_bus import MemoryBus
from cobot_safety.sim.direct_clock import DirectClock
from cobot_safety.sim.spin import StopFlag, write_summary


class ExactCdr:
    """The exact CDR length of an rclpy message (the bus's ``cdr_size``), from the recorder's own
    type store: rosbags computes the size from the message's fields, which an rclpy message has
    by the same names."""

    def __init__(self) -> None:
        self.store = typestore()
        self._defs: dict[str, Any] = {}

    def __call__(self, msg: Any, type_name: str) -> int:
        msgdef = self._defs.get(type_name)
        if msgdef is None:
            msgdef = self._defs[type_name] = self.store.get_msgdef(type_name)
        # a type without strings or sequences has one size (rosbags' size_cdr, 0 for the others)
        return 4 + (msgdef.size_cdr or msgdef.getsize_cdr(0, msg, self.store))


class DirectRun:
    """The hosts and the clock of one direct run, and what happened to its nodes."""

    def __init__(self, nodes: list[Node], plan: RunPlan) -> None:
        self.bus = MemoryBus(plan.remaps, ExactCdr())
        self.args: dict[str, argparse.Namespace] = {}
        self.hosts: dict[str, DirectHost] = {}
        self.killed: dict[str, float] = {}
        self.died: dict[str, str] = {}
        self.kills = plan.kills
        clock_args = None
        try:
            for node in nodes:
                module, args = node_args(node)
                self.args[node.name] = args
                if node.name == CLOCK:
                    clock_args = args
                    continue
                host = DirectHost(node.name, module.NODE.phase, self.bus)
                self.hosts[node.name] = host
                host.attach(module.NODE(args, host))
        except BaseException:
            self.destroy_all(summaries=False)
            raise
        if clock_args is None:
            raise ValueError(f"a run needs its {CLOCK!r} node")
        self.clock = DirectClock(clock_args, self.bus, self.hosts, name=CLOCK)
        self.clock.on_step = self._kill_due
        self.clock.on_crash = self._crashed

    def _kill_due(self) -> None:
        """The kill faults whose time has come, at the start of a step (as composed)."""
        now = self.clock.core.sim_time_s
        while self.kills and now >= self.kills[0].at:
            fault = self.kills.pop(0)
            host = self.clock.leave(fault.node)
            if host is not None:
                del self.hosts[fault.node]
                finish_node(host, self.args[fault.node])
                self.killed[fault.node] = round(now, 3)

    def _crashed(self, name: str, host: DirectHost) -> None:
        assert host.crash is not None
        if name == SNOOPER:
            raise host.crash
        host.get_logger().error(crash_report(name, host.crash))
        del self.hosts[name]
        finish_node(host, self.args[name])
        self.died[name] = describe_crash(host.crash)

    def destroy_all(self, summaries: bool = True) -> None:
        for name, host in list(self.hosts.items()):
            del self.hosts[name]
            if summaries:
                finish_node(host, self.args[name])
            else:
                host.destroy_node()


def run_direct(nodes: list[Node], plan: RunPlan, stop: StopFlag) -> RunOutcome:
    run = DirectRun(nodes, plan)
    ok, reason = False, "not started"
    try:
        run.clock.run(stop.is_set)
        if run.clock.finished is None:
            reason = "stopped by a signal"
        else:
            ok, reason = run.clock.finished.ok, run.clock.finished.reason
        if run.died:
            ok, reason = False, reason + "; died: " + ", ".join(f"{k} ({v})" for k, v in run.died.items())
    finally:
        clock_args = run.args[CLOCK]
        if clock_args.summary:
            write_summary(Path(clock_args.summary), run.clock.summary())
        run.destroy_all()
    return RunOutcome(ok, reason, 0 if ok else EXIT_FAILED, 1, run.killed, run.died)
