"""Stopping the children: the launcher's signal, then SIGTERM, a stack dump, SIGKILL; and the verdict on it.

Every stage waits a bounded time, so a hung node costs seconds, not the
run; a node that needed SIGKILL, or failed while stopping, fails a launch
that was otherwise fine.
"""

from __future__ import annotations

import signal
import time
from collections.abc import Callable

from cobot_safety.launch.children import ChildProcess
from cobot_safety.launch.result import (
    CLEAN_STOP_CODES,
    EXIT_NODE_FAILED,
    EXIT_OK,
    ChildOutcome,
    LaunchOptions,
    LaunchResult,
    StopCause,
)
from cobot_safety.launch.signals import Stop
from cobot_safety.sim.spin import EXIT_TEARDOWN_HUNG

DUMP_WAIT_S = 0.5  # for a stack dump to reach the output before SIGKILL


def wait_all(
    children: list[ChildProcess], timeout: float, stop: Stop, signals_before: int, poll: float
) -> list[ChildProcess]:
    """Wait until the children end, the timeout passes, or another signal comes."""
    deadline = time.monotonic() + timeout
    while True:
        alive = [c for c in children if c.poll() is None]
        if not alive or time.monotonic() >= deadline or len(stop.received) > signals_before:
            return alive
        time.sleep(poll)


def shutdown(
    children: list[ChildProcess], options: LaunchOptions, stop: Stop, log: Callable[[str], None]
) -> list[ChildOutcome]:
    """Pass on the signal the launcher got (SIGINT when it stops on its own),
    then SIGTERM, then SIGKILL, each after a bounded wait. A second signal to
    the launcher skips straight to SIGKILL."""
    stopped_by = {c.name: StopCause.ITSELF for c in children if c.poll() is not None}
    alive = [c for c in children if c.poll() is None]
    signals_before = len(stop.received)
    first = signal.Signals(stop.first) if stop.first is not None else signal.SIGINT
    stages = [(first, options.sigint_timeout_s)]
    if first != signal.SIGTERM:
        stages.append((signal.SIGTERM, options.sigterm_timeout_s))
    for sig, timeout in stages:
        if not alive:
            break
        if len(stop.received) > signals_before:
            log("second signal: killing the remaining nodes")
            break
        for child in alive:
            child.send(sig)
            stopped_by[child.name] = StopCause(sig.name)
        alive = wait_all(alive, timeout, stop, signals_before, options.poll_interval_s)
        if alive:
            log(f"{', '.join(c.name for c in alive)} still running {timeout:g} s after {sig.name}")
    if alive:  # where they hang, in their own output, before they go
        log(f"stacks of {', '.join(c.name for c in alive)} (SIGUSR1), then SIGKILL")
        for child in alive:
            child.send(signal.SIGUSR1)
            stopped_by[child.name] = StopCause.SIGUSR1
        alive = wait_all(alive, DUMP_WAIT_S, stop, signals_before, options.poll_interval_s)
    for child in alive:
        child.send(signal.SIGKILL)
        stopped_by[child.name] = StopCause.SIGKILL
    for child in children:
        child.wait(2.0)
        child.kill_leftovers()
        child.output.join(1.0)
    return [
        ChildOutcome(c.name, c.pid, c.poll(), stopped_by.get(c.name, StopCause.ITSELF)) for c in children
    ]


def judge_shutdown(result: LaunchResult, tolerated: set[str] | frozenset[str] = frozenset(),
                   work_done: Callable[[str], bool] = lambda _name: False) -> None:
    """A node that needed SIGKILL, or failed while stopping, fails a launch
    that was otherwise fine; but not one whose part of the run was complete
    (``work_done``: its summary says so) and whose teardown hung: it ended by
    EXIT_TEARDOWN_HUNG, or was killed because it would not exit.  Those are
    listed in the result's teardown_hangs."""
    result.teardown_hangs = [
        o.name for o in result.outcomes
        if o.returncode == EXIT_TEARDOWN_HUNG or o.stopped_by is StopCause.SIGKILL and work_done(o.name)
    ]
    if result.exit_code != EXIT_OK:
        return
    bad = [
        o
        for o in result.outcomes
        if o.name not in result.teardown_hangs
        and (o.name not in tolerated and o.stopped_by is StopCause.SIGKILL
             or (o.stopped_by is not StopCause.ITSELF and o.returncode not in CLEAN_STOP_CODES))
    ]
    if bad:
        result.exit_code = EXIT_NODE_FAILED
        result.failed_nodes = [o.name for o in bad]
        result.reason = "did not stop cleanly: " + "; ".join(
            f"node {o.name!r} {o.how} after {o.stopped_by}" for o in bad
        )
