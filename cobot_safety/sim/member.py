"""A ROS 2 node that takes part in the lockstep run (the rclpy side of cobot_safety.sim.protocol).

A member declares its phase and endpoints, waits until they are matched, and
then runs its phase of every step once the clock says so and every message
published before it has arrived.  Incoming messages are buffered per topic
and handed to ``on_step`` in a canonical order (topic, then the sort key of
the subscription, then arrival), so the node sees the same inputs in the
same order whatever the delivery order of DDS was.  Its outgoing messages
are counted, and the counts go back to the clock with every acknowledgement.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

from builtin_interfaces.msg import Time as TimeMsg
from cobot_msgs.msg import SimStep, StepAck
from rclpy.node import Node
from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy
from rclpy.time import Time

from cobot_safety.encodings import AckKind, StepKind
from cobot_safety.qos import incompatible_qos_logged
from cobot_safety.sim.crash import CrashGuard
from cobot_safety.sim.protocol import (
    ACK_TOPIC,
    CONTROL_TOPIC,
    InputGate,
    Phase,
    step_topic,
)

# Payload topics: reliable, and deep enough for any one step's traffic (the steps bound it).
PAYLOAD_QOS = QoSProfile(depth=200, reliability=ReliabilityPolicy.RELIABLE)
# Handshake topics: late joiners still get what was said before they came.
LATCHED_QOS = QoSProfile(depth=200, reliability=ReliabilityPolicy.RELIABLE, durability=DurabilityPolicy.TRANSIENT_LOCAL,
                         history=HistoryPolicy.KEEP_LAST)
STEP_QOS = QoSProfile(depth=20, reliability=ReliabilityPolicy.RELIABLE)


def to_time_msg(seconds: float) -> TimeMsg:
    ns = round(seconds * 1e9)
    return TimeMsg(sec=ns // 1_000_000_000, nanosec=ns % 1_000_000_000)


def from_time_msg(stamp: Any) -> float:
    return stamp.sec + stamp.nanosec * 1e-9


def sender_key(msg: Any) -> tuple[int, int, str]:
    """Sort key for topics with several publishers: the step, then who sent it (within one
    sender the arrival order is kept, the sort being stable).  The sender is the field that
    names it in the cell's messages: actor_id, requester, or the header's frame_id."""
    who = getattr(msg, "actor_id", "") or getattr(msg, "requester", "") or msg.header.frame_id
    return (msg.header.stamp.sec, msg.header.stamp.nanosec, who)


@dataclass(frozen=True)
class StepInfo:
    step: int
    stamp_s: float
    dt_s: float  # simulated time since the previous step (0 for the first)


class Inbox:
    """The messages that arrived since the member's last phase, in canonical order."""

    def __init__(self, order: list[str], items: dict[str, list[Any]]) -> None:
        self._order = order
        self._items = items

    def all(self, topic: str) -> list[Any]:
        return self._items.get(topic, [])

    def latest(self, topic: str) -> Any | None:
        items = self._items.get(topic)
        return items[-1] if items else None

    def everything(self) -> list[tuple[str, Any]]:
        return [(t, m) for t in self._order for m in self._items.get(t, [])]


class CountingPublisher:
    """A publisher whose messages the clock learns about."""

    def __init__(self, member: "LockstepNode", publisher: Any) -> None:
        self._member, self._pub = member, publisher
        self.topic = publisher.topic_name
        self.count = 0

    def publish(self, msg: Any) -> None:
        self._pub.publish(msg)
        self.count += 1

    def matched(self) -> int:
        return self._pub.get_subscription_count()


class LockstepNode(CrashGuard, Node):
    """Base class of every node of the twin.  Subclasses create endpoints with
    ``publisher``/``subscription`` in their constructor, call ``declare()`` at its end,
    and implement ``on_step``.  A callback that raises marks the node crashed (CrashGuard)."""

    phase: Phase = Phase.CONTROL

    def __init__(self, name: str, **kwargs: Any) -> None:
        super().__init__(name, **kwargs)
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
        pub = CountingPublisher(self, self.create_publisher(msg_type, topic, PAYLOAD_QOS))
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

    def declared_subscriptions(self) -> list[str]:
        return list(self._buffered_subs)

    def declare(self) -> None:
        """Tell the clock who we are; call after every endpoint exists."""
        ack = self._new_ack(AckKind.DECLARE)
        ack.phase = int(self.phase)
        ack.topics = list(self._counted)
        ack.types = [self._type_name(p._pub.msg_type) for p in self._counted.values()]
        ack.subscriptions = self.declared_subscriptions()
        self._ack.publish(ack)

    @staticmethod
    def _type_name(msg_type: Any) -> str:
        module = msg_type.__module__.split(".")[0]
        return f"{module}/msg/{msg_type.__name__}"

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
        self.on_stop(self._take_inbox())
        ack = self._counts(self._new_ack(AckKind.STOPPED))
        ack.header.stamp = to_time_msg(self._last_stamp or 0.0)
        self._ack.publish(ack)
        self.stopped_cleanly = True
        self.finished = True

    def on_match(self, msg: SimStep) -> None:
        """Hook for members that subscribe to what the match message lists (the recorder)."""

    def poll(self) -> None:
        """Called from the spin loop: acknowledge the match once every endpoint is matched."""
        if self._match is None or self._matched_sent:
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
        self.on_step(info, inbox)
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

    # ------------------------------------------------------------ for subclasses
    def on_step(self, step: StepInfo, inbox: Inbox) -> None:
        raise NotImplementedError

    def on_stop(self, inbox: Inbox) -> None:
        """The run is over (``inbox``: what arrived after the last phase): write what must be written."""

    def flush_publishers(self) -> list[Any]:
        """Publishers whose last messages must reach their peers before the process ends."""
        return [self._ack]

    def summary(self) -> dict[str, Any]:
        return {"node": self.get_name(), "steps": self.steps_run, "stopped_cleanly": self.stopped_cleanly,
                "published": {t: p.count for t, p in self._counted.items()},
                "received": dict(self._gate.received), "timeline": self.timeline}

