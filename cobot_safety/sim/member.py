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
from collections.abc import Callable
from typing import Any

from builtin_interfaces.msg import Time as TimeMsg
from cobot_msgs.msg import SimStep, StepAck
from rclpy.node import Node
from rclpy.qos import QoSProfile
from rclpy.time import Time

from cobot_safety.encodings import AckKind, StepKind
from cobot_safety.qos import incompatible_qos_logged
from cobot_safety.sim.core import Inbox, NodeCore, StepInfo
from cobot_safety.sim.crash import CrashGuard
from cobot_safety.sim.protocol import (
    ACK_TOPIC,
    CONTROL_TOPIC,
    EVERYTHING,
    InputGate,
    Phase,
    step_topic,
)
from cobot_safety.sim.wire import LATCHED_QOS, PAYLOAD_QOS, STEP_QOS, from_time_msg, to_time_msg


def type_name(msg_type: Any) -> str:
    """'pkg/msg/Name' of an rclpy message class."""
    module = msg_type.__module__.split(".")[0]
    return f"{module}/msg/{msg_type.__name__}"


class CountingPublisher:
    """A publisher whose messages the clock learns about."""

    def __init__(self, publisher: Any) -> None:
        self._pub = publisher
        self.topic = publisher.topic_name
        self.count = 0

    @property
    def msg_type(self) -> Any:
        return self._pub.msg_type

    def publish(self, msg: Any) -> None:
        self._pub.publish(msg)
        self.count += 1

    def matched(self) -> int:
        return self._pub.get_subscription_count()


class LockstepHost(CrashGuard, Node):
    """Hosts one core in the lockstep run.  ``attach`` the core once it has created its
    endpoints, then ``declare()``.  A callback that raises marks the node crashed (CrashGuard)."""

    def __init__(self, name: str, phase: Phase, **kwargs: Any) -> None:
        super().__init__(name, **kwargs)
        self.phase = phase
        self.core: NodeCore | None = None
        self._counted: dict[str, CountingPublisher] = {}
        self._buffered_subs: dict[str, Any] = {}
        self._sort_keys: dict[str, Callable[[Any], Any] | None] = {}
        self._buffers: dict[str, list[Any]] = {}
        self._gate = InputGate()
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
    def publisher(self, msg_type: Any, topic: str) -> CountingPublisher:
        pub = CountingPublisher(self.create_publisher(msg_type, topic, PAYLOAD_QOS))
        self._counted[pub.topic] = pub
        return pub

    def subscription(self, msg_type: Any, topic: str, sort_key: Callable[[Any], Any] | None = None,
                     raw: bool = False, qos: QoSProfile = PAYLOAD_QOS) -> str:
        """Buffer messages of ``topic`` for ``on_step``; returns the resolved topic name.  ``qos``:
        DEVICE_QOS for a device's topic, which a driver outside the run may publish best-effort."""
        holder: dict[str, str] = {}

        def arrived(msg: Any) -> None:
            name = holder["name"]
            self._buffers.setdefault(name, []).append(msg)
            self._gate.arrived(name)
            if self._pending is not None:
                self._try_run()
            elif self._stopping is not None:
                self._try_stop()

        told = incompatible_qos_logged(self.get_logger(), self.resolve_topic_name(topic))
        sub = self.create_subscription(msg_type, topic, arrived, qos, raw=raw, event_callbacks=told)
        holder["name"] = sub.topic_name
        self._buffered_subs[sub.topic_name] = sub
        self._sort_keys[sub.topic_name] = sort_key
        return sub.topic_name

    def attach(self, core: NodeCore) -> None:
        self.core = core

    def declared_subscriptions(self) -> list[str]:
        assert self.core is not None
        return [EVERYTHING] if self.core.records_everything else list(self._buffered_subs)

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
            self._gate.expect(dict(zip(msg.topics, msg.counts, strict=True)), self._buffered_subs)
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
        msg = self._match
        subs = dict(zip(msg.topics, msg.counts, strict=True))
        pubs = dict(zip(msg.topics, msg.publishers, strict=True))
        for topic, pub in self._counted.items():
            if pub.matched() < subs.get(topic, 0):
                return
        for topic, sub in self._buffered_subs.items():
            if sub.get_publisher_count() < pubs.get(topic, 0):
                return
        if self._step_sub.get_publisher_count() < 1:
            return
        self._ack.publish(self._new_ack(AckKind.MATCHED))
        self._matched_sent = True

    def _on_step_msg(self, msg: SimStep) -> None:
        if msg.kind != StepKind.STEP or self.finished:
            return
        self._pending = msg
        self._gate.expect(dict(zip(msg.topics, msg.counts, strict=True)), self._buffered_subs)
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

    def _take_inbox(self) -> Inbox:
        items: dict[str, list[Any]] = {}
        for topic, buffered in self._buffers.items():
            if buffered:
                key = self._sort_keys.get(topic)
                items[topic] = sorted(buffered, key=key) if key is not None else list(buffered)
        self._buffers = {}
        return Inbox(list(self._buffered_subs), items)

    def stamp(self) -> TimeMsg:
        """The current step's sim time, for message headers."""
        return to_time_msg(self._last_stamp or 0.0)

    def flush_publishers(self) -> list[Any]:
        """Publishers whose last messages must reach their peers before the process ends."""
        return [self._ack]

    def destroy_node(self) -> None:
        if self.core is not None:
            self.core.on_destroy()
        super().destroy_node()

    def summary(self) -> dict[str, Any]:
        mine = {"node": self.get_name(), "steps": self.steps_run, "stopped_cleanly": self.stopped_cleanly,
                "published": {t: p.count for t, p in self._counted.items()},
                "received": dict(self._gate.received), "timeline": self.timeline}
        return {**mine, **(self.core.summary() if self.core is not None else {})}
