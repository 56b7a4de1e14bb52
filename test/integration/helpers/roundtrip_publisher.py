"""Publishes one sample of every cobot_msgs type, each on its own topic, once
every publisher is matched with a subscriber; then stays until the subscriber
has left, so reliable delivery can finish. Exits 1 naming unmatched topics
when argv[1] seconds pass first."""

from __future__ import annotations

import sys
import time

import rclpy
from message_samples import samples, topic
from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy

QOS = QoSProfile(
    depth=5, reliability=ReliabilityPolicy.RELIABLE, durability=DurabilityPolicy.TRANSIENT_LOCAL
)


def _spin_until(node, condition, deadline: float) -> bool:
    while not condition():
        if time.monotonic() >= deadline:
            return False
        rclpy.spin_once(node, timeout_sec=0.05)
    return True


def main() -> int:
    timeout = float(sys.argv[1])
    rclpy.init()
    node = rclpy.create_node("roundtrip_publisher")
    pubs = {
        name: node.create_publisher(type(msg), topic(name), QOS) for name, msg in samples().items()
    }
    deadline = time.monotonic() + timeout
    if not _spin_until(
        node, lambda: all(p.get_subscription_count() for p in pubs.values()), deadline
    ):
        unmatched = [topic(n) for n, p in pubs.items() if not p.get_subscription_count()]
        print(
            f"expected a subscriber on every topic within {timeout:g} s, "
            f"found none on: {', '.join(unmatched)}",
            file=sys.stderr,
        )
        return 1
    for name, msg in samples().items():
        pubs[name].publish(msg)
    print("published all samples", flush=True)
    _spin_until(
        node,
        lambda: not any(p.get_subscription_count() for p in pubs.values()),
        time.monotonic() + timeout,
    )
    node.destroy_node()
    rclpy.shutdown()
    return 0


if __name__ == "__main__":
    sys.exit(main())
