"""Spinning hosted nodes: one process per node, or all of them in one (composed).

rclpy's EventsExecutor is used: on this 2-core machine it delivers about
fifteen times more callbacks per second than the SingleThreadedExecutor.  Its
``spin()`` does not return on a signal, so the loop below spins in short
slices and checks a stop flag that our own signal handlers set.
"""

from __future__ import annotations

import argparse
import faulthandler
import json
import signal
import sys
import threading
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

from cobot_safety.files import write_atomic

SLICE_S = 0.02
TEARDOWN_S = 3.0  # within the launcher's grace after SIGINT
DUMP_SIGNAL = signal.SIGUSR1  # the launcher sends it before SIGKILL: every thread's stack to stderr
# A node whose run was complete and whose teardown then hung is ended by this signal (its default
# action, sent by the kernel's timer: no Python code has to run), so that its exit status alone
# tells the launcher "the work was done, only the teardown hung".  Popen's returncode is then
# EXIT_TEARDOWN_HUNG; a teardown that hangs after an incomplete run still exits 1.
TEARDOWN_HUNG_SIGNAL = signal.SIGALRM
EXIT_TEARDOWN_HUNG = -TEARDOWN_HUNG_SIGNAL
# The key of a node's summary that says its part of the run was complete when it was written
# (a lockstep or live member's own flag of that name, and the process ending as planned).
STOPPED_CLEANLY = "stopped_cleanly"


class StopFlag:
    """Set by SIGINT/SIGTERM (or by the caller); the spin loop ends when it is set."""

    def __init__(self) -> None:
        self.event = threading.Event()
        self.signal: int | None = None

    def install(self) -> None:
        """Our handlers for SIGINT and SIGTERM, and a stack dump on SIGUSR1.

        A process stuck in a C call (rclpy, DDS) never runs a Python signal
        handler; faulthandler's dump is written from C, so the launcher can
        show where a node hung before it kills it."""
        if threading.current_thread() is threading.main_thread():
            for sig in (signal.SIGINT, signal.SIGTERM):
                signal.signal(sig, self._handle)
            faulthandler.register(DUMP_SIGNAL, all_threads=True)

    def _handle(self, signum: int, _frame: object) -> None:
        self.signal = signum
        self.event.set()

    def is_set(self) -> bool:
        return self.event.is_set()


def spin(nodes: Sequence[Any], stop: StopFlag, context: Any = None, until: Callable[[], bool] | None = None,
         pollers: Sequence[Callable[[], None]] = ()) -> None:
    """Spin ``nodes`` until ``stop`` is set, every lockstep node has finished, or ``until()``."""
    from rclpy.experimental.events_executor import EventsExecutor

    executor = EventsExecutor(context=context) if context is not None else EventsExecutor()
    for node in nodes:
        executor.add_node(node)
    members = [n for n in nodes if hasattr(n, "finished")]
    try:
        while not stop.is_set():
            executor.spin_once(timeout_sec=SLICE_S)
            for node in members:
                node.poll()
                if getattr(node, "crash", None) is not None:
                    raise node.crash  # alone in its process: the process ends with the node
            for poller in pollers:
                poller()
            if until is not None and until():
                break
            if until is None and members and all(n.finished for n in members):
                break
    finally:
        for node in nodes:
            executor.remove_node(node)
        executor.shutdown() if hasattr(executor, "shutdown") else None


def flush(publishers: Sequence[Any], timeout_s: float = 2.0) -> None:
    """Wait until reliable publishers' last messages are acknowledged (the process is about to end).

    ``timeout_s`` bounds the whole flush, not each publisher: a node with many
    publishers whose peers have already left would otherwise outlast the
    launcher's grace period after SIGINT and be killed."""
    import time

    from rclpy.duration import Duration

    deadline = time.monotonic() + timeout_s
    for pub in publishers:
        left = deadline - time.monotonic()
        if left <= 0:
            return
        try:
            pub.wait_for_all_acked(Duration(nanoseconds=int(left * 1e9)))
        except Exception:  # noqa: BLE001 - best effort at shutdown; the peer may be gone
            pass


def node_process(parser: argparse.ArgumentParser, make_node: Callable[[argparse.Namespace], Any],
                 argv: list[str] | None = None) -> int:
    """The main of a node process: parse, init rclpy without its signal handlers, spin, summarise."""
    import rclpy
    from rclpy.signals import SignalHandlerOptions
    from rclpy.utilities import remove_ros_args

    full = list(sys.argv if argv is None else [sys.argv[0], *argv])
    parser.add_argument("--summary", type=Path, default=None, help="write a JSON summary of the node's run here")
    args = parser.parse_args(remove_ros_args(full)[1:])
    stop = StopFlag()
    stop.install()
    rclpy.init(args=full, signal_handler_options=SignalHandlerOptions.NO)
    node = None
    clean = False
    try:
        node = make_node(args)
        spin([node], stop)
        if hasattr(node, "close"):
            node.close()  # a live host without a lead: its core finishes now
        flush(getattr(node, "flush_publishers", lambda: [])())
        clean = exit_status(stop, node) == 0 and getattr(node, STOPPED_CLEANLY, True)
    finally:
        if node is not None and args.summary is not None:
            write_summary(args.summary, {**node.summary(), STOPPED_CLEANLY: clean})
        teardown(node, clean)
    return exit_status(stop, node)


def exit_status(stop: StopFlag, node: Any) -> int:
    """0, or 128+N when signal N stopped the node before its part of the run was over (the
    launcher tells that from finishing; its own SIGINT at shutdown counts as clean)."""
    unfinished = stop.signal is not None and not getattr(node, "finished", True)
    return 128 + stop.signal if unfinished else 0


def teardown(node: Any, clean: bool) -> None:
    """Destroy the node and shut rclpy down, in at most TEARDOWN_S; the process ends right after.

    rclpy's teardown can hang inside DDS (destroying a publisher or the node)
    after a node's work is done; the launcher would then SIGKILL the node and
    fail a run whose bag and summary are complete.  Bounded, a hung teardown
    ends the process after TEARDOWN_S with every thread's stack on stderr.
    After a ``clean`` run (the summary says so) the end is TEARDOWN_HUNG_SIGNAL;
    after an unclean run it is exit 1.  Both timers fire without the GIL (the
    kernel's, faulthandler's C thread), so a hang that holds it is bounded too.
    (A hang later, while the interpreter finalises, ends in the launcher's
    SIGKILL; the summary tells it the run was complete.)"""
    import rclpy

    if clean:
        faulthandler.register(TEARDOWN_HUNG_SIGNAL, all_threads=True, chain=True)  # stacks, then the default action
        signal.setitimer(signal.ITIMER_REAL, TEARDOWN_S)
    else:
        faulthandler.dump_traceback_later(TEARDOWN_S, exit=True)
    try:
        if node is not None:
            node.destroy_node()
        rclpy.try_shutdown()
    finally:
        if clean:
            signal.setitimer(signal.ITIMER_REAL, 0)
        else:
            faulthandler.cancel_dump_traceback_later()


def stopped_cleanly(summary: Path) -> bool:
    """Whether a node's summary says its part of the run was complete (False when it wrote none)."""
    try:
        return json.loads(summary.read_text()).get(STOPPED_CLEANLY) is True
    except (OSError, ValueError, AttributeError):
        return False


def write_summary(path: Path, data: dict[str, Any]) -> None:
    """One line of JSON: an indented dump takes json's pure-Python encoder, 10 to 20 times slower on the
    hosts' step timelines, and a campaign writes ten of these a test (``python -m json.tool`` shows one)."""
    write_atomic(path, json.dumps(data, sort_keys=True) + "\n")
