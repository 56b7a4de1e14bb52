"""Fault injection for runs: kill a node, or silence a sensor, at a sim time.

``kill:NODE@T`` ends the node at sim time T (its process gets SIGKILL; composed,
the node is destroyed); ``silence:NODE@T`` makes a sensor node stop publishing
at T while it runs on.  The runner watches /clock like any outside observer.
"""

from __future__ import annotations

import os
import re
import signal
import threading
from collections.abc import Callable
from dataclasses import dataclass
from enum import StrEnum

FAULT = re.compile(r"^(kill|silence):([A-Za-z][A-Za-z0-9_]*)@([0-9]+(?:\.[0-9]*)?)$")


class FaultKind(StrEnum):
    """The faults --fault knows; the value is how the command line spells it."""

    KILL = "kill"  # the node ends (its process gets SIGKILL; composed, it is destroyed)
    SILENCE = "silence"  # a sensor node runs on but publishes nothing


@dataclass(frozen=True)
class Fault:
    kind: FaultKind
    node: str
    at: float


def parse_fault(text: str) -> Fault:
    m = FAULT.match(text)
    if not m:
        raise ValueError(f"--fault: expected kill:NODE@SECONDS or silence:NODE@SECONDS, found {text!r}")
    return Fault(FaultKind(m.group(1)), m.group(2), float(m.group(3)))


class SimTimeWatcher:
    """Follows /clock on a domain from this process (own context, own thread)."""

    def __init__(self, domain_id: int) -> None:
        import rclpy
        from rclpy.context import Context
        from rclpy.executors import SingleThreadedExecutor
        from rclpy.signals import SignalHandlerOptions
        from rosgraph_msgs.msg import Clock

        from cobot_safety.sim.wire import PAYLOAD_QOS, from_time_msg

        self.now = 0.0
        self._context = Context()
        rclpy.init(context=self._context, domain_id=domain_id, signal_handler_options=SignalHandlerOptions.NO)
        self._node = rclpy.create_node(f"_cobot_fault_watcher_{os.getpid()}", context=self._context,
                                       enable_rosout=False, start_parameter_services=False)

        def tick(msg: Clock) -> None:
            self.now = from_time_msg(msg.clock)

        self._node.create_subscription(Clock, "/clock", tick, PAYLOAD_QOS)
        self._executor = SingleThreadedExecutor(context=self._context)
        self._executor.add_node(self._node)
        self._thread = threading.Thread(target=self._spin, daemon=True)
        self._thread.start()

    def _spin(self) -> None:
        while self._context.ok():
            try:
                self._executor.spin_once(timeout_sec=0.05)
            except Exception:  # noqa: BLE001 - the context is shutting down
                return

    def close(self) -> None:
        self._context.try_shutdown()
        self._thread.join(2.0)


class Killer:
    """Kills the processes of ``kill`` faults when sim time passes their time."""

    def __init__(self, faults: list[Fault], now: Callable[[], float]) -> None:
        self.pending = [f for f in faults if f.kind is FaultKind.KILL]
        self.now = now
        self.killed: set[str] = set()
        self.times: dict[str, float] = {}  # node -> sim time of the kill

    def poll(self, children: list) -> None:  # noqa: ANN001 - launch.children.ChildProcess
        t = self.now()
        for fault in list(self.pending):
            if t >= fault.at:
                self.pending.remove(fault)
                pid = next((c.pid for c in children if c.name == fault.node), None)
                if pid is not None:
                    self.killed.add(fault.node)
                    try:
                        os.killpg(pid, signal.SIGKILL)
                    except ProcessLookupError:
                        pass
                    self.times[fault.node] = round(t, 3)
