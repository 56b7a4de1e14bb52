"""What both hosts do alike: a core's endpoints, its inbox in canonical order, the match check.

The lockstep host and the live host differ in when they run a core's turn,
not in how they count what it publishes, buffer what it reads, or tell that
the run's endpoints are matched; that is written once here.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from cobot_msgs.msg import SimStep
from rclpy.node import Node
from rclpy.qos import QoSProfile

from cobot_safety.qos import incompatible_qos_logged
from cobot_safety.sim.core import Inbox, NodeCore
from cobot_safety.sim.crash import CrashGuard
from cobot_safety.sim.protocol import InputGate
from cobot_safety.sim.wire import PAYLOAD_QOS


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


class HostNode(CrashGuard, Node):
    """The rclpy node under a core.  Subclasses say what an arrival does (``_arrived``).
    A callback that raises marks the node crashed (CrashGuard)."""

    def __init__(self, name: str, **kwargs: Any) -> None:
        super().__init__(name, **kwargs)
        self.core: NodeCore | None = None
        self._counted: dict[str, CountingPublisher] = {}
        self._subs: dict[str, Any] = {}
        self._sort_keys: dict[str, Callable[[Any], Any] | None] = {}
        self._buffers: dict[str, list[Any]] = {}
        self._gate = InputGate()

    def publisher(self, msg_type: Any, topic: str, qos: QoSProfile = PAYLOAD_QOS) -> CountingPublisher:
        pub = CountingPublisher(self.create_publisher(msg_type, topic, qos))
        self._counted[pub.topic] = pub
        return pub

    def subscription(self, msg_type: Any, topic: str, sort_key: Callable[[Any], Any] | None = None,
                     raw: bool = False, qos: QoSProfile = PAYLOAD_QOS) -> str:
        """Messages of ``topic`` for the core; returns the resolved topic name.  ``qos``:
        DEVICE_QOS for a device's topic, which a driver may publish best-effort."""
        holder: dict[str, str] = {}

        def arrived(msg: Any) -> None:
            self._arrived(holder["name"], msg)

        told = incompatible_qos_logged(self.get_logger(), self.resolve_topic_name(topic))
        sub = self.create_subscription(msg_type, topic, arrived, qos, raw=raw, event_callbacks=told)
        holder["name"] = sub.topic_name
        self._subs[sub.topic_name] = sub
        self._sort_keys[sub.topic_name] = sort_key
        return sub.topic_name

    def _arrived(self, topic: str, msg: Any) -> None:
        raise NotImplementedError

    def unmatched(self) -> list[str]:
        """Subscriptions matched with fewer publishers than this node's view of the graph shows."""
        return sorted(t for t, s in self._subs.items() if s.get_publisher_count() < self.count_publishers(t))

    def _take_inbox(self) -> Inbox:
        """What was buffered, in canonical order (Inbox.canonical); emptied."""
        buffered, self._buffers = self._buffers, {}
        return Inbox.canonical(list(self._subs), buffered, self._sort_keys)

    def _endpoints_matched(self, match: SimStep) -> bool:
        """Every publisher sees the member subscriptions the match lists, every subscription the publishers."""
        subs = dict(zip(match.topics, match.counts, strict=True))
        pubs = dict(zip(match.topics, match.publishers, strict=True))
        return (all(p.matched() >= subs.get(t, 0) for t, p in self._counted.items())
                and all(s.get_publisher_count() >= pubs.get(t, 0) for t, s in self._subs.items()))

    def _published(self) -> dict[str, int]:
        return {t: p.count for t, p in self._counted.items()}

    def destroy_node(self) -> None:
        if self.core is not None:
            self.core.on_destroy()
        super().destroy_node()
