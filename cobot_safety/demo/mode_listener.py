"""Demo node: answers every DistanceMeasurement with a SafetyModeRequest,
using the demo's toy mapping (FAR -> NORMAL, NEAR -> SSMON, CLOSE -> SRMST)."""

from __future__ import annotations

import argparse
from collections import Counter
from typing import Any

from cobot_msgs.msg import DistanceMeasurement, SafetyModeRequest
from rclpy.node import Node
from rclpy.qos import QoSProfile, ReliabilityPolicy

from cobot_safety.demo.logic import DEMO_MODE_FOR_CLASS
from cobot_safety.demo.topics import DISTANCE_TOPIC, SAFETY_MODE_REQUEST_TOPIC
from cobot_safety.encodings import DistanceClass
from cobot_safety.node_main import run_node

RELIABLE = QoSProfile(depth=50, reliability=ReliabilityPolicy.RELIABLE)


class ModeListener(Node):
    def __init__(self, args: argparse.Namespace) -> None:
        super().__init__("mode_listener")
        self._received: Counter[str] = Counter()
        self._answered: Counter[str] = Counter()
        self._invalid = 0
        self._pub = self.create_publisher(SafetyModeRequest, SAFETY_MODE_REQUEST_TOPIC, RELIABLE)
        self.create_subscription(DistanceMeasurement, DISTANCE_TOPIC, self._on_distance, RELIABLE)

    def _on_distance(self, msg: DistanceMeasurement) -> None:
        try:
            cls = DistanceClass(msg.classification)
        except ValueError:
            self._invalid += 1
            self.get_logger().error(
                f"expected classification in {[c.value for c in DistanceClass]}, "
                f"found {msg.classification} from {msg.sensor_id!r}"
            )
            return
        self._received[cls.name] += 1
        mode = DEMO_MODE_FOR_CLASS[cls]
        answer = SafetyModeRequest()
        answer.header.stamp = self.get_clock().now().to_msg()
        answer.mode = int(mode)
        answer.requester = self.get_name()
        answer.reason = f"{msg.sensor_id}: {msg.distance:.2f} m is {cls.name}"
        self._pub.publish(answer)
        self._answered[mode.name] += 1

    def summary(self) -> dict[str, Any]:
        return {
            "node": self.get_name(),
            "received": sum(self._received.values()),
            "received_by_class": dict(self._received),
            "invalid": self._invalid,
            "answered": sum(self._answered.values()),
            "answered_by_mode": dict(self._answered),
        }


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    return run_node(parser, ModeListener, argv)


if __name__ == "__main__":
    raise SystemExit(main())
