"""Every node of the graph in this one process, on one executor (run_graph --compose).

The same node classes and the same lockstep protocol as the separate
processes, over the same DDS, so the run takes the same steps and records
the same bag; only the process boundaries are gone, which makes a campaign
several times faster.  A ``kill`` fault destroys the node at its time; a node
whose callback raises (sim.crash) is destroyed the same way and the others go
on, but the run fails, as when a node's process dies.  A crash of the snooper
ends the run.
"""

from __future__ import annotations

import argparse
import importlib
import os
from pathlib import Path
from typing import Any

from cobot_safety.launch.child_env import ros_isolation
from cobot_safety.run.graph import CLOCK, SNOOPER, Node
from cobot_safety.run.outcome import EXIT_FAILED, RunOutcome
from cobot_safety.run.plan import RunPlan
from cobot_safety.sim.clock_core import ClockState
from cobot_safety.sim.crash import crash_report, describe_crash
from cobot_safety.sim.hosting import add_host_options, make_hosted
from cobot_safety.sim.spin import SLICE_S, StopFlag, flush, write_summary


def node_args(node: Node) -> tuple[Any, argparse.Namespace]:
    """The node's module and its command line parsed, as its own process would parse it."""
    module = importlib.import_module(node.module)
    parser = module.build_parser()
    parser.add_argument("--summary", default=None)
    if node.name == CLOCK:
        return module, parser.parse_args(list(node.args))
    return module, add_host_options(parser).parse_args(list(node.args))


def _make(node: Node) -> tuple[Any, Any]:
    module, args = node_args(node)
    if node.name == CLOCK:
        return module.NODE(args, name=node.name), args
    return make_hosted(module.NODE, args, node.name), args


def run_composed(nodes: list[Node], domain_id: int, plan: RunPlan, stop: StopFlag) -> RunOutcome:
    import rclpy
    from rclpy.experimental.events_executor import EventsExecutor
    from rclpy.signals import SignalHandlerOptions

    for key, value in ros_isolation(domain_id, os.environ).items():
        os.environ[key] = value
    ros_args = ["--ros-args", *[x for r in plan.remaps for x in ("-r", r)]] if plan.remaps else []
    rclpy.init(args=["compose", *ros_args], domain_id=domain_id, signal_handler_options=SignalHandlerOptions.NO)
    made: dict[str, tuple[Any, Any]] = {}
    killed: dict[str, float] = {}
    died: dict[str, str] = {}
    ok, reason = False, "not started"
    try:
        for node in nodes:
            made[node.name] = _make(node)
        clock = made[CLOCK][0]
        executor = EventsExecutor()
        for n, _ in made.values():
            executor.add_node(n)
        kills = plan.kills
        alive = dict(made)
        while not stop.is_set() and clock.finished is None:
            executor.spin_once(timeout_sec=SLICE_S)
            for name, (n, _) in list(alive.items()):
                if name != CLOCK:
                    n.guarded(n.poll)()
            clock.poll()
            for name in [name for name, (n, _) in alive.items() if getattr(n, "crash", None) is not None]:
                n, args = alive[name]
                if name == SNOOPER:
                    raise n.crash
                n.get_logger().error(crash_report(name, n.crash))
                del alive[name]
                executor.remove_node(n)
                finish_node(n, args)
                died[name] = describe_crash(n.crash)
            while kills and clock.core.sim_time_s >= kills[0].at and clock.core.state is ClockState.RUN:
                fault = kills.pop(0)
                if fault.node in alive:
                    n, args = alive.pop(fault.node)
                    executor.remove_node(n)
                    finish_node(n, args)
                    killed[fault.node] = round(clock.core.sim_time_s, 3)
        flush([n._ack for n, _ in alive.values() if hasattr(n, "_ack")])
        if clock.finished is None:
            reason = "stopped by a signal"
        else:
            ok, reason = clock.finished.ok, clock.finished.reason
        if died:
            ok, reason = False, reason + "; died: " + ", ".join(f"{k} ({v})" for k, v in died.items())
        for n, args in alive.values():
            executor.remove_node(n)
            finish_node(n, args)
        executor.shutdown() if hasattr(executor, "shutdown") else None
    finally:
        rclpy.try_shutdown()
    return RunOutcome(ok, reason, 0 if ok else EXIT_FAILED, 1, killed, died)


def finish_node(node: Any, args: Any) -> None:
    """The node's summary (if its command line asks for one), then the node is destroyed."""
    if getattr(args, "summary", None):
        write_summary(Path(args.summary), node.summary())
    node.destroy_node()
