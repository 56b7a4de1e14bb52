"""The in-memory bus of the direct host: topics, their endpoints, and CDR bytes in flight.

Publishing serialises a message to CDR (rclpy.serialization, as rmw does on
the wire), so the recorder writes the bytes a DDS subscriber would have
received and a message that does not serialise fails as it would over DDS.
Nothing is delivered at once: the bytes wait in flight until the host calls
``deliver()`` (the direct clock does at the end of every phase, see
cobot_safety.sim.direct_clock), then every subscription of the topic gets
them, in the order the subscriptions were made.  The bus is also the run's
ROS graph: which topics exist, with which types, who publishes them; nothing
outside the process exists.

A delivered message is deserialised once (``decode``) and the one object goes
to every subscriber that takes it deserialised: where DDS gives each its own
copy, the cores share it, so a core must never change a message it received
(none does: every core builds what it publishes afresh).  Deserialising per
subscriber was a tenth of a direct test.

Topic names are resolved as rclpy resolves them for a node in the root
namespace: a relative name gets a leading slash, ``~/x`` is the node's own,
and the run's ``--remap FROM:=TO`` rules apply to the resolved name (the first
rule that matches wins).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

from rclpy.qos import QoSProfile
from rclpy.serialization import deserialize_message, serialize_message

from cobot_safety.sim.host_base import type_name
from cobot_safety.sim.wire import PAYLOAD_QOS


class RemapError(ValueError):
    """A remap rule the in-memory graph does not apply (a node-specific or a special one)."""


def _absolute(name: str, node: str) -> str:
    if name.startswith("~"):
        return f"/{node}{name[1:]}" if name != "~" else f"/{node}"
    return name if name.startswith("/") else "/" + name


def parse_remaps(rules: tuple[str, ...]) -> list[tuple[str, str]]:
    """``FROM:=TO`` rules as (absolute from, to); node-specific (``node:FROM:=TO``) and special
    (``__node:=``) rules are refused, they mean nothing to a bus without ROS arguments."""
    parsed = []
    for rule in rules:
        source, sep, target = rule.partition(":=")
        if not sep or not source or not target or ":" in source or source.startswith("__"):
            raise RemapError(f"--remap: expected FROM:=TO (a topic of every node), found {rule!r}")
        parsed.append((source, target))
    return parsed


@dataclass(frozen=True)
class MemoryEndpoint:
    """A publisher in the graph, shaped like rclpy's TopicEndpointInfo where the cores read it."""

    node_name: str
    topic_type: str
    qos_profile: QoSProfile = field(default_factory=lambda: PAYLOAD_QOS)


@dataclass
class BusSubscription:
    owner: str
    topic: str
    arrived: Callable[[bytes], None]  # the owner's buffer (it deserialises, or keeps the bytes)


class MemoryPublisher:
    """What CountingPublisher wraps: an rclpy publisher's face (topic_name, msg_type, publish,
    get_subscription_count) over the bus."""

    def __init__(self, bus: MemoryBus, node: str, msg_type: Any, topic: str, qos: QoSProfile = PAYLOAD_QOS) -> None:
        self._bus = bus
        self._type = type_name(msg_type)
        self.msg_type = msg_type
        self.topic_name = topic
        bus.advertise(node, topic, msg_type, qos)

    def publish(self, msg: Any) -> None:
        data = serialize_message(msg)
        if self._bus.cdr_size is not None:
            data = data[:self._bus.cdr_size(msg, self._type)]
        self._bus.send(self.topic_name, data)

    def get_subscription_count(self) -> int:
        return self._bus.subscription_count(self.topic_name)


CdrSize = Callable[[Any, str], int]  # (message, 'pkg/msg/Name') -> its exact CDR length, header included


class MemoryBus:
    """``cdr_size``: rclpy's serialize_message returns Fast-CDR's *estimated* length, which can
    run a few bytes of junk past the message, where DDS sends the exact length; a bag with the
    longer payloads is refused by readers that check the size (rosbags).  Given, the bus cuts
    every payload to its exact length, so the bytes are the wire's."""

    def __init__(self, remaps: tuple[str, ...] = (), cdr_size: CdrSize | None = None) -> None:
        self._remaps = parse_remaps(remaps)
        self.cdr_size = cdr_size
        self._subscriptions: dict[str, list[BusSubscription]] = {}
        self._publishers: dict[str, list[MemoryEndpoint]] = {}
        self._in_flight: list[tuple[str, bytes]] = []
        self.delivered = 0
        self._decoded_for: bytes | None = None  # the payload whose messages _decoded holds
        self._decoded: dict[Any, Any] = {}

    # ------------------------------------------------------------ the graph
    def resolve(self, topic: str, node: str) -> str:
        name = _absolute(topic, node)
        for source, target in self._remaps:
            if _absolute(source, node) == name:
                return _absolute(target, node)
        return name

    def advertise(self, node: str, topic: str, msg_type: Any, qos: QoSProfile = PAYLOAD_QOS) -> None:
        self._publishers.setdefault(topic, []).append(MemoryEndpoint(node, type_name(msg_type), qos))

    def subscribe(self, subscription: BusSubscription) -> None:
        self._subscriptions.setdefault(subscription.topic, []).append(subscription)

    def leave(self, node: str) -> None:
        """A node is gone: its subscriptions get nothing more, its publishers leave the graph."""
        for topic, subs in self._subscriptions.items():
            self._subscriptions[topic] = [s for s in subs if s.owner != node]
        for topic, pubs in self._publishers.items():
            self._publishers[topic] = [p for p in pubs if p.node_name != node]

    def subscription_count(self, topic: str) -> int:
        return len(self._subscriptions.get(topic, []))

    def topic_names_and_types(self) -> list[tuple[str, list[str]]]:
        """As rclpy's Node.get_topic_names_and_types: every topic with a publisher."""
        return sorted((t, sorted({p.topic_type for p in pubs})) for t, pubs in self._publishers.items() if pubs)

    def publishers_info(self, topic: str) -> list[MemoryEndpoint]:
        return list(self._publishers.get(topic, []))

    # ------------------------------------------------------------ the traffic
    def send(self, topic: str, data: bytes) -> None:
        self._in_flight.append((topic, data))

    def decode(self, data: bytes, msg_type: Any) -> Any:
        """The message of a payload being delivered, deserialised once for all its subscribers."""
        if self._decoded_for is not data:
            self._decoded_for, self._decoded = data, {}
        msg = self._decoded.get(msg_type)
        if msg is None:
            msg = self._decoded[msg_type] = deserialize_message(data, msg_type)
        return msg

    def in_flight(self) -> int:
        return len(self._in_flight)

    def deliver(self) -> None:
        """Everything in flight to every subscription of its topic, in publishing order."""
        flight, self._in_flight = self._in_flight, []
        for topic, data in flight:
            for subscription in self._subscriptions.get(topic, ()):
                subscription.arrived(data)
        self.delivered += len(flight)
        self._decoded_for, self._decoded = None, {}
