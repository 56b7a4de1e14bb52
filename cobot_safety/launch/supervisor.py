"""Run a set of nodes: start, wait for discovery, supervise, shut down.

Exit codes of a launch, so that scripts can tell the causes apart:
0 all nodes ran and stopped cleanly; 1 a node crashed, exited early or had to
be killed; 3 the nodes did not discover each other in time; 128+N the launcher
was stopped by signal N (130 for SIGINT, 143 for SIGTERM).
"""

from __future__ import annotations

import signal
import sys
import threading
import time
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from dataclasses import dataclass, field
from typing import Protocol, TextIO

from cobot_safety.launch.children import ChildProcess, describe_returncode
from cobot_safety.launch.spec import NodeSpec, check_unique

EXIT_OK = 0
EXIT_NODE_FAILED = 1
EXIT_DISCOVERY_TIMEOUT = 3

# Exit statuses that count as a clean stop once we asked a node to stop.
DUMP_WAIT_S = 0.5  # for a stack dump to reach the output before SIGKILL
_CLEAN_STOP_CODES = {0, -signal.SIGINT, -signal.SIGTERM, 128 + signal.SIGINT, 128 + signal.SIGTERM}


class GraphProbe(Protocol):
    """What the supervisor needs from the ROS graph: the nodes it can see."""

    def visible_nodes(self) -> set[str]: ...

    def close(self) -> None: ...


@dataclass(frozen=True)
class LaunchOptions:
    """Bounds of a launch. Every wait is bounded; none of them sleeps blindly."""

    discovery_timeout_s: float = 20.0
    duration_s: float | None = None  # None: run until a signal or a node ends
    sigint_timeout_s: float = 5.0
    sigterm_timeout_s: float = 3.0
    poll_interval_s: float = 0.05
    # The node whose clean exit ends the run (the lockstep clock); the others may then
    # exit on their own too.  None: any exit ends the run as a failure.
    lead: str | None = None

    def __post_init__(self) -> None:
        for name in (
            "discovery_timeout_s",
            "sigint_timeout_s",
            "sigterm_timeout_s",
            "poll_interval_s",
        ):
            value = getattr(self, name)
            if not value > 0:
                raise ValueError(f"expected {name} > 0, found {value}")
        if self.duration_s is not None and not self.duration_s >= 0:
            raise ValueError(f"expected duration_s >= 0 or None, found {self.duration_s}")

    @property
    def shutdown_bound_s(self) -> float:
        """Longest a shutdown can take: SIGINT wait, SIGTERM wait, SIGKILL reap."""
        return self.sigint_timeout_s + self.sigterm_timeout_s + 2.0


@dataclass(frozen=True)
class ChildOutcome:
    """How one child ended."""

    name: str
    pid: int
    returncode: int | None
    stopped_by: str  # "itself", "SIGINT", "SIGTERM", "SIGKILL"

    @property
    def how(self) -> str:
        if self.returncode is None:
            return "still running after SIGKILL"
        return describe_returncode(self.returncode)


@dataclass
class LaunchResult:
    """What happened, for the caller to print or act on."""

    exit_code: int
    reason: str
    domain_id: int
    discovery_s: float | None = None
    outcomes: list[ChildOutcome] = field(default_factory=list)
    failed_nodes: list[str] = field(default_factory=list)

    @property
    def ok(self) -> bool:
        return self.exit_code == EXIT_OK


class _Stop:
    """Signals received by the launcher, recorded by the handler."""

    def __init__(self) -> None:
        self.received: list[int] = []
        self.event = threading.Event()

    def handler(self, signum: int, _frame: object) -> None:
        self.received.append(signum)
        self.event.set()

    @property
    def first(self) -> int | None:
        return self.received[0] if self.received else None


@contextmanager
def _forward_signals(stop: _Stop) -> Iterator[None]:
    """Catch SIGINT and SIGTERM for the duration of the launch; the launch loop
    passes them on to the children. Only possible in the main thread."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    previous = {sig: signal.signal(sig, stop.handler) for sig in (signal.SIGINT, signal.SIGTERM)}
    try:
        yield
    finally:
        for sig, handler in previous.items():
            signal.signal(sig, handler)


class _Log:
    def __init__(self, sink: TextIO, lock: threading.Lock) -> None:
        self._sink = sink
        self._lock = lock

    def __call__(self, text: str) -> None:
        with self._lock:
            self._sink.write(f"[launch] {text}\n")
            self._sink.flush()


def _first_failure(children: list[ChildProcess], tolerated: set[str] | frozenset[str] = frozenset(),
                   lead: str | None = None) -> tuple[ChildProcess, int] | None:
    """A child that ended although nobody asked it to stop.  With a lead, a clean exit
    of another child is not a failure (it finished its part); a tolerated child (one a
    fault injection killed) may end in any way."""
    for child in children:
        code = child.poll()
        if code is None or child.name in tolerated:
            continue
        if lead is not None and code == 0 and child.name != lead:
            continue
        return child, code
    return None


def _failure_reason(child: ChildProcess, code: int) -> str:
    verb = "exited early" if code == 0 else "crashed"
    return f"node {child.name!r} {verb} ({describe_returncode(code)}, pid {child.pid})"


def _wait_for_discovery(
    children: list[ChildProcess],
    probe: GraphProbe,
    options: LaunchOptions,
    stop: _Stop,
    start: float,
) -> tuple[str, float, str, list[str]]:
    """Poll the graph until every expected node is visible. Returns (state,
    seconds, detail, nodes to blame), state being 'ok', 'failed', 'signal' or
    'timeout'. A node that dies meanwhile is reported as such, not as missing."""
    expected = {
        c.spec.fully_qualified_ros_name: c.name
        for c in children
        if c.spec.fully_qualified_ros_name is not None
    }
    deadline = start + options.discovery_timeout_s
    seen: set[str] = set()
    while True:
        if stop.first is not None:
            return "signal", time.monotonic() - start, "", []
        failure = _first_failure(children)
        if failure is not None:
            return "failed", time.monotonic() - start, _failure_reason(*failure), [failure[0].name]
        seen = probe.visible_nodes()
        missing = sorted(set(expected) - seen)
        if not missing:
            return "ok", time.monotonic() - start, "", []
        if time.monotonic() >= deadline:
            others = sorted(seen - set(expected))
            detail = (
                f"nodes did not appear in the ROS graph within {options.discovery_timeout_s:g} s "
                "of their start: "
                f"expected {', '.join(missing)} "
                f"(node {', '.join(repr(expected[m]) for m in missing)}), "
                f"found {', '.join(sorted(set(expected) & seen) + others) or 'none'}"
            )
            return "timeout", time.monotonic() - start, detail, [expected[m] for m in missing]
        stop.event.wait(options.poll_interval_s)


def _wait_all(
    children: list[ChildProcess], timeout: float, stop: _Stop, signals_before: int, poll: float
) -> list[ChildProcess]:
    """Wait until the children end, the timeout passes, or another signal comes."""
    deadline = time.monotonic() + timeout
    while True:
        alive = [c for c in children if c.poll() is None]
        if not alive or time.monotonic() >= deadline or len(stop.received) > signals_before:
            return alive
        time.sleep(poll)


def _shutdown(
    children: list[ChildProcess], options: LaunchOptions, stop: _Stop, log: _Log
) -> list[ChildOutcome]:
    """Pass on the signal the launcher got (SIGINT when it stops on its own),
    then SIGTERM, then SIGKILL, each after a bounded wait. A second signal to
    the launcher skips straight to SIGKILL."""
    stopped_by: dict[str, str] = {c.name: "itself" for c in children if c.poll() is not None}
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
            stopped_by[child.name] = sig.name
        alive = _wait_all(alive, timeout, stop, signals_before, options.poll_interval_s)
        if alive:
            log(f"{', '.join(c.name for c in alive)} still running {timeout:g} s after {sig.name}")
    if alive:  # where they hang, in their own output, before they go
        log(f"stacks of {', '.join(c.name for c in alive)} (SIGUSR1), then SIGKILL")
        for child in alive:
            child.send(signal.SIGUSR1)
            stopped_by[child.name] = "SIGUSR1"
        alive = _wait_all(alive, DUMP_WAIT_S, stop, signals_before, options.poll_interval_s)
    for child in alive:
        child.send(signal.SIGKILL)
        stopped_by[child.name] = "SIGKILL"
    for child in children:
        child.wait(2.0)
        child.kill_leftovers()
        child.output.join(1.0)
    return [
        ChildOutcome(c.name, c.pid, c.poll(), stopped_by.get(c.name, "itself")) for c in children
    ]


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
) -> LaunchResult:
    """Start every spec on domain_id, wait for the ROS graph to show them,
    supervise them for options.duration_s (or until a signal), stop them.

    probe_factory is called after the children are started (never fork after
    DDS threads exist) and returns the graph view used for discovery.
    """
    options = options or LaunchOptions()
    check_unique(specs)
    output = output or sys.stdout
    lock = threading.Lock()
    log = _Log(log_sink or sys.stderr, lock)
    width = max(len(s.name) for s in specs)
    stop = _Stop()
    children: list[ChildProcess] = []
    result: LaunchResult
    with _forward_signals(stop):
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
                    on_poll, tolerated if tolerated is not None else set(),
                )
            finally:
                probe.close()
        except BaseException:
            _shutdown(children, options, stop, log)
            raise
        result.outcomes = _shutdown(children, options, stop, log)
    _judge_shutdown(result, tolerated or set())
    for outcome in result.outcomes:
        log(f"{outcome.name} (pid {outcome.pid}): {outcome.how}, stopped by {outcome.stopped_by}")
    log(("ok: " if result.ok else "FAILED: ") + result.reason)
    return result


def _supervise(
    children: list[ChildProcess],
    probe: GraphProbe,
    options: LaunchOptions,
    stop: _Stop,
    log: _Log,
    domain_id: int,
    started: float,
    on_discovered: Callable[[float], None] | None,
    on_poll: Callable[[list[ChildProcess]], None] | None = None,
    tolerated: set[str] | None = None,
) -> LaunchResult:
    tolerated = tolerated if tolerated is not None else set()
    state, seconds, detail, blamed = _wait_for_discovery(children, probe, options, stop, started)
    if state == "signal":
        return _signalled(stop, domain_id, None)
    if state == "failed":
        return LaunchResult(EXIT_NODE_FAILED, detail, domain_id, failed_nodes=blamed)
    if state == "timeout":
        return LaunchResult(EXIT_DISCOVERY_TIMEOUT, detail, domain_id, seconds, failed_nodes=blamed)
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
        if lead is not None and lead.poll() == 0:
            # the others were told to finish by the lead; give them the time to end on their own
            _wait_all(children, options.sigint_timeout_s, stop, len(stop.received), options.poll_interval_s)
            return LaunchResult(EXIT_OK, f"{lead.name} ended the run", domain_id, seconds)
        failure = _first_failure(children, tolerated, options.lead)
        if failure is not None:
            return LaunchResult(
                EXIT_NODE_FAILED,
                _failure_reason(*failure),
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


def _signalled(stop: _Stop, domain_id: int, seconds: float | None) -> LaunchResult:
    signum = stop.first or signal.SIGINT
    name = signal.Signals(signum).name
    return LaunchResult(
        128 + signum, f"stopped by {name}; passed it on to every node", domain_id, seconds
    )


def _judge_shutdown(result: LaunchResult, tolerated: set[str] | frozenset[str] = frozenset()) -> None:
    """A node that needed SIGKILL, or failed while stopping, fails a launch
    that was otherwise fine."""
    if result.exit_code != EXIT_OK:
        return
    bad = [
        o
        for o in result.outcomes
        if o.name not in tolerated and o.stopped_by == "SIGKILL"
        or (o.stopped_by != "itself" and o.returncode not in _CLEAN_STOP_CODES)
    ]
    if bad:
        result.exit_code = EXIT_NODE_FAILED
        result.failed_nodes = [o.name for o in bad]
        result.reason = "did not stop cleanly: " + "; ".join(
            f"node {o.name!r} {o.how} after {o.stopped_by}" for o in bad
        )
