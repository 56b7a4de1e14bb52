"""Subscribes to one topic per cobot_msgs type, and writes every message it
receives, as plain data, to the JSON file given as argv[1]. Exits 0 once it has
one of each, 1 naming the missing types when argv[2] seconds pass first."""

from __future__ import annotations

import json
import sys
import time

import rclpy
from message_samples import samples, topic
from msgconv import to_plain
from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy

QOS = QoSProfile(
    depth=5, reliability=ReliabilityPolicy.RELIABLE, durability=DurabilityPolicy.TRANSIENT_LOCAL
)


def main() -> int:
    out_path, timeout = sys.argv[1], float(sys.argv[2])
    rclpy.init()
    node = rclpy.create_node("roundtrip_subscriber")
    received: dict[str, object] = {}
    for name, sample in samples().items():
        node.create_subscription(
            type(sample),
            topic(name),
            lambda msg, name=name: received.setdefault(name, to_plain(msg)),
            QOS,
        )
    print("subscriber ready", flush=True)
    deadline = time.monotonic() + timeout
    while len(received) < len(samples()) and time.monotonic() < deadline:
        rclpy.spin_once(node, timeout_sec=0.1)
    with open(out_path, "w", encoding="utf-8") as f:
        json.dump(received, f, ensure_ascii=False, indent=1)
    missing = sorted(set(samples()) - set(received))
    node.destroy_node()
    rclpy.shutdown()
    if missing:
        print(
            f"expected one message of each type within {timeout:g} s, "
            f"found none of: {', '.join(missing)}",
            file=sys.stderr,
        )
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
