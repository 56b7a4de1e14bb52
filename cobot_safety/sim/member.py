"""The lockstep host: runs a node's core as a member of the lockstep run (the rclpy side of
cobot_safety.sim.protocol).

A member declares its phase and endpoints, waits until they are matched, and
then runs its core's phase of every step once the clock says so and every
message published before it has arrived.  Incoming messages are buffered per
topic and handed to the core's ``on_step`` in a canonical order (topic, then
the sort key of the subscription, then arrival), so the core sees the same
inputs in the same order whatever the delivery order of DDS was.  Its
outgoing messages are counted, and the counts go back to the clock with
every acknowledgement.
"""

from __future__ import annotations

import time
from typing import Any

from builtin_interfaces.msg import Time as TimeMsg
from cobot_msgs.msg import SimStep, StepAck
from rclpy.time import Time

from cobot_safety.encodings import AckKind, StepKind
from cobot_safety.sim.core import NodeCore, StepInfo
from cobot_safety.sim.host_base import HostNode, type_name
from cobot_safety.sim.protocol import (
    ACK_TOPIC,
    CONTROL_TOPIC,
    EVERYTHING,
    Phase,
    step_topic,
)
from cobot_safety.sim.wire import LATCHED_QOS, STEP_QOS, from_time_msg, to_time_msg


class LockstepHost(HostNode):
    """Hosts one core in the lockstep run.  ``attach`` the core once it has created its
    endpoints, then ``declare()``.  A callback that raises marks the node crashed (CrashGuard)."""

    def __init__(self, name: str, phase: Phase, **kwargs: Any) -> None:
        super().__init__(name, **kwargs)
        self.phase = phase
        self._pending: SimStep | None = None
        self._match: SimStep | None = None
        self._stopping: SimStep | None = None
        self._matched_sent = False
        self._last_stamp: float | None = None
        self.finished = False
        self.stopped_cleanly = False
        self.steps_run = 0
        self.timeline: list[tuple[int, float, float]] = []  # (step, monotonic start, end) of each phase run
        clock = self.get_clock()
        clock._set_ros_time_is_active(True)  # sim time, set from the lockstep clock's steps
        clock.set_ros_time_override(Time(seconds=0, clock_type=clock.clock_type))
        self._ack = self.create_publisher(StepAck, ACK_TOPIC, LATCHED_QOS)
        self.create_subscription(SimStep, CONTROL_TOPIC, self._on_control, LATCHED_QOS)
        self._step_sub = self.create_subscription(SimStep, step_topic(self.phase), self._on_step_msg, STEP_QOS)

    # ------------------------------------------------------------ endpoints
    def _arrived(self, topic: str, msg: Any) -> None:
        self._buffers.setdefault(topic, []).append(msg)
        self._gate.arrived(topic)
        if self._pending is not None:
            self._try_run()
        elif self._stopping is not None:
            self._try_stop()

    def attach(self, core: NodeCore) -> None:
        self.core = core

    def declared_subscriptions(self) -> list[str]:
        assert self.core is not None
        return [EVERYTHING] if self.core.records_everything else list(self._subs)

    def declare(self) -> None:
        """Tell the clock who we are; call after every endpoint exists."""
        ack = self._new_ack(AckKind.DECLARE)
        ack.phase = int(self.phase)
        ack.topics = list(self._counted)
        ack.types = [type_name(p.msg_type) for p in self._counted.values()]
        ack.subscriptions = self.declared_subscriptions()
        self._ack.publish(ack)

    # ------------------------------------------------------------ the protocol
    def _new_ack(self, kind: AckKind) -> StepAck:
        ack = StepAck()
        ack.kind = int(kind)
        ack.member = self.get_name()
        return ack

    def _counts(self, ack: StepAck) -> StepAck:
        ack.topics = list(self._counted)
        ack.counts = [p.count for p in self._counted.values()]
        return ack

    def _on_control(self, msg: SimStep) -> None:
        if msg.kind == StepKind.MATCH and self._match is None:
            self._match = msg
            self.on_match(msg)
            self.poll()
        elif msg.kind == StepKind.STOP and not self.finished and self._stopping is None:
            self._stopping = msg
            self._gate.expect(dict(zip(msg.topics, msg.counts, strict=True)), self._subs)
            self._try_stop()

    def _try_stop(self) -> None:
        """Finish once everything members published has arrived (the recorder must have it all)."""
        if self._stopping is None or self._gate.missing():
            return
        self._stopping = None
        assert self.core is not None
        self.core.on_stop(self._take_inbox(), dict(self._gate.expected))
        ack = self._counts(self._new_ack(AckKind.STOPPED))
        ack.header.stamp = to_time_msg(self._last_stamp or 0.0)
        self._ack.publish(ack)
        self.stopped_cleanly = True
        self.finished = True

    def on_match(self, msg: SimStep) -> None:
        assert self.core is not None
        self.core.on_match(list(zip(msg.topics, msg.types, msg.publishers, strict=True)))

    def poll(self) -> None:
        """Called from the spin loop: acknowledge the match once every endpoint is matched."""
        if self._match is None:
            return
        if self.core is not None and not self.finished:
            self.core.on_poll()
        if self._matched_sent:
            return
        if not self._endpoints_matched(self._match) or self._step_sub.get_publisher_count() < 1:
            return
        self._ack.publish(self._new_ack(AckKind.MATCHED))
        self._matched_sent = True

    def _on_step_msg(self, msg: SimStep) -> None:
        if msg.kind != StepKind.STEP or self.finished:
            return
        self._pending = msg
        self._gate.expect(dict(zip(msg.topics, msg.counts, strict=True)), self._subs)
        self._try_run()

    def _try_run(self) -> None:
        msg = self._pending
        if msg is None or self._gate.missing():
            return
        self._pending = None
        stamp = from_time_msg(msg.header.stamp)
        clock = self.get_clock()
        clock.set_ros_time_override(Time(seconds=stamp, clock_type=clock.clock_type))
        info = StepInfo(int(msg.step), stamp, 0.0 if self._last_stamp is None else stamp - self._last_stamp)
        self._last_stamp = stamp
        inbox = self._take_inbox()
        started = time.monotonic()
        assert self.core is not None
        self.core.on_step(info, inbox)
        self.timeline.append((info.step, started, time.monotonic()))
        self.steps_run += 1
        ack = self._counts(self._new_ack(AckKind.DONE))
        ack.step, ack.phase = msg.step, msg.phase
        ack.header.stamp = msg.header.stamp
        self._ack.publish(ack)

    def stamp(self) -> TimeMsg:
        """The current step's sim time, for message headers."""
        return to_time_msg(self._last_stamp or 0.0)

    def flush_publishers(self) -> list[Any]:
        """Publishers whose last messages must reach their peers before the process ends."""
        return [self._ack]

    def summary(self) -> dict[str, Any]:
        mine = {"node": self.get_name(), "steps": self.steps_run, "stopped_cleanly": self.stopped_cleanly,
                "published": self._published(),
                "received": dict(self._gate.received), "timeline": self.timeline}
        return {**mine, **(self.core.summary() if self.core is not None else {})}
