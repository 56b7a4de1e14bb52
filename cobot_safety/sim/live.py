"""The live host: runs a node's core on the ROS clock, beside real drivers.

No steps and no clock node: the core runs on a timer of the node's clock (ROS
time: the wall clock, or /clock when ``use_sim_time`` is set), which fires
whether or not anything arrived, and, if the core is event-driven, on every
arriving message at once.  So a sensor that falls silent is noticed on time,
and a decision follows its cause without waiting for a tick.

With a lead (``run_graph --live``: the clock node in live mode, which steps
nothing) the host first declares itself and waits until its endpoints are
matched and the lead says START, so that the recorder misses nothing; at the
end the lead says HALT (stop publishing, report the counts) and then STOP to
the recorder, with the final counts, so that the bag is complete.  Without a
lead (``cobot_safety.deploy``) the core starts at once and stops with the
process.
"""

from __future__ import annotations

from typing import Any

from cobot_msgs.msg import SimStep, StepAck

from cobot_safety.encodings import AckKind, StepKind
from cobot_safety.sim.core import Inbox, LiveTiming, NodeCore, StepInfo
from cobot_safety.sim.host_base import HostNode, type_name
from cobot_safety.sim.protocol import ACK_TOPIC, CONTROL_TOPIC, EVERYTHING
from cobot_safety.sim.wire import LATCHED_QOS


class LiveHost(HostNode):
    """Hosts one core live.  ``attach`` the core once it has created its endpoints, then
    ``declare()`` (with a lead) or ``start()`` (without).  A callback that raises marks the
    node crashed (CrashGuard)."""

    def __init__(self, name: str, led: bool, **kwargs: Any) -> None:
        super().__init__(name, **kwargs)
        self.led = led
        self.timing: LiveTiming | None = None
        self._timer: Any = None
        self._running = False
        self._match: SimStep | None = None
        self._matched_sent = False
        self._stopping = False
        self._turn_stamp: Any = None
        self._last_turn: float | None = None
        self.finished = False
        self.stopped_cleanly = False
        self.turns = 0
        self.arrival_turns = 0
        if led:
            self._ack = self.create_publisher(StepAck, ACK_TOPIC, LATCHED_QOS)
            self.create_subscription(SimStep, CONTROL_TOPIC, self._on_control, LATCHED_QOS)

    def attach(self, core: NodeCore) -> None:
        self.core = core
        self.timing = core.live_timing()

    def stamp(self) -> Any:
        """The current turn's ROS time, for message headers."""
        return self._turn_stamp if self._turn_stamp is not None else self.get_clock().now().to_msg()

    # ------------------------------------------------------------ turns
    def start(self) -> None:
        """Begin: the timer, and turns on arrival."""
        assert self.timing is not None and self.core is not None
        self._running = True
        self.core.on_start(self.get_clock().now().nanoseconds * 1e-9)
        if self.timing.rate_hz is not None:
            self._timer = self.create_timer(1.0 / self.timing.rate_hz, self._tick)
        if self.timing.on_arrival and any(self._buffers.values()):
            self._turn(self._take_inbox(), heartbeat=False)

    def _arrived(self, topic: str, msg: Any) -> None:
        if self.finished:
            return
        self._gate.arrived(topic)
        assert self.timing is not None
        if self._running and self.timing.on_arrival:
            self._turn(Inbox([topic], {topic: [msg]}), heartbeat=False)
        elif self._running or not self.led:
            self._buffers.setdefault(topic, []).append(msg)
        if self._stopping:
            self._try_stop()

    def _tick(self) -> None:
        if self._running:
            self._turn(self._take_inbox(), heartbeat=True)

    def _turn(self, inbox: Inbox, heartbeat: bool) -> None:
        assert self.core is not None
        now = self.get_clock().now()
        self._turn_stamp = now.to_msg()
        stamp_s = now.nanoseconds * 1e-9
        info = StepInfo(self.turns, stamp_s, 0.0 if self._last_turn is None else stamp_s - self._last_turn, heartbeat)
        self._last_turn = stamp_s
        self.core.on_step(info, inbox)
        self.turns += 1
        self.arrival_turns += 0 if heartbeat else 1

    # ------------------------------------------------------------ the lead's protocol
    def _new_ack(self, kind: AckKind) -> StepAck:
        ack = StepAck(kind=int(kind), member=self.get_name())
        ack.topics = list(self._counted)
        ack.counts = [p.count for p in self._counted.values()]
        return ack

    def declare(self) -> None:
        """Tell the lead who we are; call after every endpoint exists."""
        assert self.core is not None
        ack = self._new_ack(AckKind.DECLARE)
        ack.phase = int(self.core.phase)
        ack.types = [type_name(p.msg_type) for p in self._counted.values()]
        ack.subscriptions = [EVERYTHING] if self.core.records_everything else list(self._subs)
        ack.counts = []
        self._ack.publish(ack)

    def _on_control(self, msg: SimStep) -> None:
        assert self.core is not None
        if msg.kind == StepKind.MATCH and self._match is None:
            self._match = msg
            self.core.on_match(list(zip(msg.topics, msg.types, msg.publishers, strict=True)))
            self.poll()
        elif msg.kind == StepKind.START and not self._running and not self.finished:
            self.start()
        elif msg.kind == StepKind.HALT and not self.finished and not self.core.records_everything:
            self._halt()
        elif msg.kind == StepKind.STOP and not self.finished and not self._stopping:
            self._stopping = True
            self._gate.expect(dict(zip(msg.topics, msg.counts, strict=True)), self._subs)
            self._try_stop()

    def _halt(self) -> None:
        """Stop publishing and report the final counts."""
        self._running = False
        if self._timer is not None:
            self._timer.cancel()
        self._ack.publish(self._new_ack(AckKind.STOPPED))
        self.stopped_cleanly = self.finished = True

    def _try_stop(self) -> None:
        """The recorder finishes once everything the members published has arrived."""
        if self._gate.missing():
            return
        assert self.core is not None
        self._stopping = False
        self.core.on_stop(self._take_inbox(), dict(self._gate.expected))
        self._halt()

    def poll(self) -> None:
        """Called from the spin loop: acknowledge the match once every endpoint is matched."""
        if self.core is not None and not self.finished and (self._match is not None or not self.led):
            self.core.on_poll()
        if self._match is None or self._matched_sent:
            return
        if not self._endpoints_matched(self._match):
            return
        self._ack.publish(self._new_ack(AckKind.MATCHED))
        self._matched_sent = True

    def close(self) -> None:
        """The process ends without a lead's STOP (Ctrl-C on a real cell): let the core finish."""
        if self.core is not None and not self.finished:
            self._running = False
            self.core.on_stop(self._take_inbox(), {})
            self.finished = True
            self.stopped_cleanly = True

    def flush_publishers(self) -> list[Any]:
        return [self._ack] if self.led else []

    def summary(self) -> dict[str, Any]:
        mine = {"node": self.get_name(), "host": "live", "turns": self.turns, "arrival_turns": self.arrival_turns,
                "stopped_cleanly": self.stopped_cleanly, "published": self._published(),
                "received": dict(self._gate.received)}
        return {**mine, **(self.core.summary() if self.core is not None else {})}
