"""Every node of the graph in this one process, on one executor (run_graph --compose).

The same node classes and the same lockstep protocol as the separate
processes, over the same DDS, so the run takes the same steps and records
the same bag; only the process boundaries are gone, which makes a campaign
several times faster.  A ``kill`` fault destroys the node at its time; a node
whose callback raises (sim.crash) is destroyed the same way and the others go
on, but the run fails, as when a node's process dies.  A crash of the snooper
ends the run.

Destroying a node can hang inside rclpy/DDS after its summary is written.
Each destroy (and rclpy's shutdown) runs in a thread the run waits TEARDOWN_S
for; a node whose destroy does not return by then is left behind and listed
in the outcome's teardown_hangs, and the run goes on to its summary.  A hang
that holds the GIL stops every thread of the process, the waiting one too:
then faulthandler's timer (a C thread) ends the process with every stack on
stderr and exit 1, before the summary is printed (the run fails, with the
stacks that show where).  One process cannot do better: only a process
boundary (run_graph without --compose) survives such a hang with a verdict.
"""

from __future__ import annotations

import argparse
import faulthandler
import importlib
import os
import threading
from collections.abc import Callable
from pathlib import Path
from typing import Any

from cobot_safety.launch.child_env import ros_isolation
from cobot_safety.node_common import remap_args
from cobot_safety.run.graph import CLOCK, SNOOPER, Node
from cobot_safety.run.outcome import EXIT_FAILED, RunOutcome
from cobot_safety.run.plan import RunPlan
from cobot_safety.sim.clock_terms import ClockState
from cobot_safety.sim.crash import crash_report, describe_crash
from cobot_safety.sim.hosting import add_host_options, make_hosted
from cobot_safety.sim.spin import SLICE_S, TEARDOWN_S, StopFlag, flush, write_summary

GIL_HANG_S = TEARDOWN_S + 2.0  # a wait for a teardown thread that has not returned by then: the GIL is held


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
    ros_args = remap_args(plan.remaps)
    rclpy.init(args=["compose", *ros_args], domain_id=domain_id, signal_handler_options=SignalHandlerOptions.NO)
    made: dict[str, tuple[Any, Any]] = {}
    killed: dict[str, float] = {}
    died: dict[str, str] = {}
    hung: list[str] = []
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
                _finish(name, n, args, hung)
                died[name] = describe_crash(n.crash)
            while kills and clock.core.sim_time_s >= kills[0].at and clock.core.state is ClockState.RUN:
                fault = kills.pop(0)
                if fault.node in alive:
                    n, args = alive.pop(fault.node)
                    executor.remove_node(n)
                    _finish(fault.node, n, args, hung)
                    killed[fault.node] = round(clock.core.sim_time_s, 3)
        flush([n._ack for n, _ in alive.values() if hasattr(n, "_ack")])
        if clock.finished is None:
            reason = "stopped by a signal"
        else:
            ok, reason = clock.finished.ok, clock.finished.reason
        if died:
            ok, reason = False, reason + "; died: " + ", ".join(f"{k} ({v})" for k, v in died.items())
        for name, (n, args) in alive.items():
            executor.remove_node(n)
            _finish(name, n, args, hung)
        executor.shutdown() if hasattr(executor, "shutdown") else None
    finally:
        if not _bounded(rclpy.try_shutdown):
            hung.append("rclpy shutdown")
    return RunOutcome(ok, reason, 0 if ok else EXIT_FAILED, 1, killed, died, hung)


def write_node_summary(node: Any, args: Any) -> None:
    """The node's summary, if its command line asks for one."""
    if getattr(args, "summary", None):
        write_summary(Path(args.summary), node.summary())


def finish_node(node: Any, args: Any) -> None:
    """The node's summary, then the node is destroyed (in memory, a destroy cannot hang)."""
    write_node_summary(node, args)
    node.destroy_node()


def _finish(name: str, node: Any, args: Any, hung: list[str]) -> None:
    """The node's summary, then its destroy, bounded: a node whose destroy hangs is listed in ``hung``."""
    write_node_summary(node, args)
    if not _bounded(node.destroy_node):
        node.get_logger().error(f"{name}: destroy_node did not return in {TEARDOWN_S:g} s; left behind")
        hung.append(name)


def _bounded(call: Callable[[], object]) -> bool:
    """Run ``call`` in a daemon thread and wait TEARDOWN_S for it: whether it returned (or raised) in time.

    The timer armed meanwhile is for a hang that holds the GIL: this thread could not even
    notice the timeout, so the process ends (faulthandler, exit 1) with every thread's stack."""
    done = threading.Event()
    errors: list[BaseException] = []

    def run() -> None:
        try:
            call()
        except BaseException as exc:  # noqa: BLE001 - raised again in the caller's thread
            errors.append(exc)
        finally:
            done.set()

    faulthandler.dump_traceback_later(GIL_HANG_S, exit=True)
    try:
        threading.Thread(target=run, name="teardown", daemon=True).start()
        returned = done.wait(TEARDOWN_S)
    finally:
        faulthandler.cancel_dump_traceback_later()
    if errors:
        raise errors[0]
    return returned
