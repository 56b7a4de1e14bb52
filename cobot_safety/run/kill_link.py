"""The runner's side of a kill fault in separate processes: kill while the clock holds.

The clock node is told the kill times (``--hold-at``) and holds before the step
at which one is due (cobot_safety.sim.kill_holds says why).  Here the runner
hears that HOLD, sends SIGKILL to the process group of every node whose kill
is due at that step, waits until each process has exited (so that none can
take a part in the step), and answers on the clock's acknowledgement topic:
KILLED for each, then RESUME.  The launcher calls ``Killer.poll`` at every look
at its children, from discovery on; the link's thread only collects HOLDs.
"""

from __future__ import annotations

import os
import signal
import threading
from collections import deque
from typing import Protocol

from cobot_safety.encodings import AckKind, StepKind
from cobot_safety.run.faults import Fault, FaultKind


class Child(Protocol):
    """What the killer needs of a launched node (cobot_safety.launch.children.ChildProcess)."""

    @property
    def name(self) -> str: ...
    @property
    def pid(self) -> int: ...
    def poll(self) -> int | None: ...


class Link(Protocol):
    def take_holds(self) -> list[tuple[int, float]]: ...
    def killed(self, member: str, step: int) -> None: ...
    def resume(self, step: int) -> None: ...


class HoldLink:
    """The runner's node on the run's domain (own context, own thread): HOLDs in, KILLED and RESUME out."""

    def __init__(self, domain_id: int) -> None:
        import rclpy
        from cobot_msgs.msg import SimStep, StepAck
        from rclpy.context import Context
        from rclpy.executors import SingleThreadedExecutor
        from rclpy.signals import SignalHandlerOptions

        from cobot_safety.sim.protocol import ACK_TOPIC, HOLD_TOPIC
        from cobot_safety.sim.wire import LATCHED_QOS, from_time_msg

        self._ack_type = StepAck
        self._holds: deque[tuple[int, float]] = deque()
        self._context = Context()
        rclpy.init(context=self._context, domain_id=domain_id, signal_handler_options=SignalHandlerOptions.NO)
        self._node = rclpy.create_node(f"_cobot_fault_runner_{os.getpid()}", context=self._context,
                                       enable_rosout=False, start_parameter_services=False)

        def hold(msg: SimStep) -> None:
            if msg.kind == StepKind.HOLD:
                self._holds.append((int(msg.step), from_time_msg(msg.header.stamp)))

        self._node.create_subscription(SimStep, HOLD_TOPIC, hold, LATCHED_QOS)
        # latched as the clock's subscription is: an answer sent before the clock has matched this writer still arrives
        self._acks = self._node.create_publisher(StepAck, ACK_TOPIC, LATCHED_QOS)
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

    def take_holds(self) -> list[tuple[int, float]]:
        out = []
        while self._holds:
            out.append(self._holds.popleft())
        return out

    def _answer(self, kind: int, member: str, step: int) -> None:
        self._acks.publish(self._ack_type(kind=kind, member=member, step=step))

    def killed(self, member: str, step: int) -> None:
        self._answer(int(AckKind.KILLED), member, step)

    def resume(self, step: int) -> None:
        self._answer(int(AckKind.RESUME), "", step)

    def close(self) -> None:
        self._context.try_shutdown()
        self._thread.join(2.0)


class Killer:
    """Kills the processes of ``kill`` faults at the clock's HOLD for their step."""

    def __init__(self, faults: list[Fault], link: Link | None) -> None:
        self.pending = sorted((f for f in faults if f.kind is FaultKind.KILL), key=lambda f: f.at)
        self.link = link
        self.killed: set[str] = set()  # the launcher tolerates these children's ends
        self.times: dict[str, float] = {}  # node -> sim time of the step it was killed before
        self._holds: deque[tuple[int, float]] = deque()
        self._dying: list[Child] = []

    def poll(self, children: list[Child]) -> None:
        if self.link is None:
            return
        self._holds.extend(self.link.take_holds())
        while self._holds:
            step, t = self._holds[0]
            if not self._dying:
                self._kill_due(t, children)
            if any(child.poll() is None for child in self._dying):
                return  # not gone yet: the step must not begin while it could still take part
            for child in self._dying:
                self.link.killed(child.name, step)
            self._dying = []
            self.link.resume(step)
            self._holds.popleft()

    def _kill_due(self, t: float, children: list[Child]) -> None:
        while self.pending and t >= self.pending[0].at:
            fault = self.pending.pop(0)
            child = next((c for c in children if c.name == fault.node and c.poll() is None), None)
            if child is None:  # gone already (it died, or an earlier fault took it)
                continue
            self.killed.add(fault.node)
            self.times[fault.node] = round(t, 3)
            try:
                os.killpg(child.pid, signal.SIGKILL)
            except ProcessLookupError:
                pass
            self._dying.append(child)
