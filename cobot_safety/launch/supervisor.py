"""Run a set of nodes: start, wait for discovery, supervise, shut down.

Exit codes of a launch, so that scripts can tell the causes apart:
0 all nodes ran and stopped cleanly (a node whose teardown hung after its
part of the run was complete counts as stopped, and is listed); 1 a node
crashed, exited early or had to be killed (or, among the nodes that may leave,
died while the others went on);
3 the nodes did not discover each other in time; 128+N the launcher was
stopped by signal N (130 for SIGINT, 143 for SIGTERM).

This module is the loop; the result types (result), the discovery wait
(discovery), the launcher's signals (signals) and the staged stop (shutdown)
live beside it.
"""

from __future__ import annotations

import signal
import sys
import threading
import time
from collections.abc import Callable
from typing import TextIO

from cobot_safety.launch.children import ChildProcess
from cobot_safety.launch.discovery import (
    Discovery,
    GraphProbe,
    failure_reason,
    first_failure,
    wait_for_discovery,
)
from cobot_safety.launch.result import (
    EXIT_DISCOVERY_TIMEOUT,
    EXIT_NODE_FAILED,
    EXIT_OK,
    Departure,
    LaunchOptions,
    LaunchResult,
)
from cobot_safety.launch.shutdown import judge_shutdown, shutdown, wait_all
from cobot_safety.launch.signals import Stop, forward_signals
from cobot_safety.launch.spec import NodeSpec, check_unique
from cobot_safety.sim.spin import EXIT_TEARDOWN_HUNG


class _Log:
    def __init__(self, sink: TextIO, lock: threading.Lock) -> None:
        self._sink = sink
        self._lock = lock

    def __call__(self, text: str) -> None:
        with self._lock:
            self._sink.write(f"[launch] {text}\n")
            self._sink.flush()


def run_launch(
    specs: list[NodeSpec],
    domain_id: int,
    probe_factory: Callable[[int], GraphProbe],
    options: LaunchOptions | None = None,
    output: TextIO | None = None,
    log_sink: TextIO | None = None,
    on_discovered: Callable[[float], None] | None = None,
    on_poll: Callable[[list[ChildProcess]], None] | None = None,
    tolerated: set[str] | None = None,
    work_done: Callable[[str], bool] | None = None,
) -> LaunchResult:
    """Start every spec on domain_id, wait for the ROS graph to show them,
    supervise them for options.duration_s (or until a signal), stop them.

    probe_factory is called after the children are started (never fork after
    DDS threads exist) and returns the graph view used for discovery.
    work_done(name) says whether a node's part of the run was complete: if so,
    a node that had to be killed at the end only hung in its teardown.
    """
    options = options or LaunchOptions()
    check_unique(specs)
    output = output or sys.stdout
    lock = threading.Lock()
    log = _Log(log_sink or sys.stderr, lock)
    width = max(len(s.name) for s in specs)
    stop = Stop()
    children: list[ChildProcess] = []
    departed: list[Departure] = []
    result: LaunchResult
    with forward_signals(stop):
        started = time.monotonic()
        try:
            for spec in specs:
                child = ChildProcess(spec, domain_id, output, lock, width)
                children.append(child)
                log(f"started {spec.name} (pid {child.pid}): {' '.join(spec.argv)}")
            probe = probe_factory(domain_id)
            try:
                result = _supervise(
                    children, probe, options, stop, log, domain_id, started, on_discovered,
                    on_poll, tolerated if tolerated is not None else set(), departed,
                )
            finally:
                probe.close()
        except BaseException:
            shutdown(children, options, stop, log)
            raise
        result.outcomes = shutdown(children, options, stop, log)
    judge_departures(result, departed)
    judge_shutdown(result, tolerated or set(), work_done or (lambda _name: False))
    for outcome in result.outcomes:
        log(f"{outcome.name} (pid {outcome.pid}): {outcome.how}, stopped by {outcome.stopped_by}")
    if result.teardown_hangs:
        log(f"teardown hung after a complete run (not a failure): {', '.join(result.teardown_hangs)}")
    log(("ok: " if result.ok else "FAILED: ") + result.reason)
    return result


def _supervise(
    children: list[ChildProcess],
    probe: GraphProbe,
    options: LaunchOptions,
    stop: Stop,
    log: _Log,
    domain_id: int,
    started: float,
    on_discovered: Callable[[float], None] | None,
    on_poll: Callable[[list[ChildProcess]], None] | None = None,
    tolerated: set[str] | None = None,
    departed: list[Departure] | None = None,
) -> LaunchResult:
    tolerated = tolerated if tolerated is not None else set()
    departed = departed if departed is not None else []
    found = wait_for_discovery(children, probe, options, stop, started, on_poll, tolerated)
    seconds = found.seconds
    if found.state is Discovery.SIGNAL:
        return _signalled(stop, domain_id, None)
    if found.state is Discovery.FAILED:
        return LaunchResult(EXIT_NODE_FAILED, found.detail, domain_id, failed_nodes=found.blamed)
    if found.state is Discovery.TIMEOUT:
        return LaunchResult(EXIT_DISCOVERY_TIMEOUT, found.detail, domain_id, seconds, failed_nodes=found.blamed)
    log(
        f"all {len(children)} nodes discovered {seconds:.2f} s after start, "
        f"on ROS_DOMAIN_ID={domain_id}"
    )
    if on_discovered is not None:
        on_discovered(seconds)
    deadline = None if options.duration_s is None else time.monotonic() + options.duration_s
    lead = next((c for c in children if c.name == options.lead), None)
    while True:
        if on_poll is not None:
            on_poll(children)
        if lead is not None and lead.poll() in (0, EXIT_TEARDOWN_HUNG):
            # the others were told to finish by the lead; give them the time to end on their own
            wait_all(children, options.sigint_timeout_s, stop, len(stop.received), options.poll_interval_s)
            return LaunchResult(EXIT_OK, f"{lead.name} ended the run", domain_id, seconds)
        failure = first_failure(children, tolerated | {d.name for d in departed}, options.lead)
        while failure is not None and options.may_leave(failure[0].name):
            child, code = failure
            departed.append(Departure(child.name, child.pid, code, round(time.monotonic() - started, 3)))
            log(f"{failure_reason(child, code)}; the others go on without it")
            failure = first_failure(children, tolerated | {d.name for d in departed}, options.lead)
        if failure is not None:
            return LaunchResult(
                EXIT_NODE_FAILED,
                failure_reason(*failure),
                domain_id,
                seconds,
                failed_nodes=[failure[0].name],
            )
        if stop.first is not None:
            return _signalled(stop, domain_id, seconds)
        if deadline is not None and time.monotonic() >= deadline:
            return LaunchResult(
                EXIT_OK, f"ran {options.duration_s:g} s and stopped every node", domain_id, seconds
            )
        stop.event.wait(options.poll_interval_s)


def judge_departures(result: LaunchResult, departed: list[Departure]) -> None:
    """A node that died while the others went on fails a launch that was otherwise fine."""
    result.departed = list(departed)
    if not departed or result.exit_code != EXIT_OK:
        return
    result.exit_code = EXIT_NODE_FAILED
    result.failed_nodes = [d.name for d in departed]
    result.reason += "; died: " + ", ".join(f"{d.name} ({d.how}, {d.after_s:g} s after start)" for d in departed)


def _signalled(stop: Stop, domain_id: int, seconds: float | None) -> LaunchResult:
    signum = stop.first or signal.SIGINT
    name = signal.Signals(signum).name
    return LaunchResult(
        128 + signum, f"stopped by {name}; passed it on to every node", domain_id, seconds
    )
