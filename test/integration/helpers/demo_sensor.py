"""A small node for the launcher tests: publishes DistanceMeasurements at --rate Hz."""

from __future__ import annotations

import argparse
from typing import Any

from cobot_msgs.msg import DistanceMeasurement
from rclpy.node import Node
from rclpy.qos import QoSProfile, ReliabilityPolicy

from cobot_safety.encodings import classify_distance
from cobot_safety.sim.spin import node_process

RELIABLE = QoSProfile(depth=50, reliability=ReliabilityPolicy.RELIABLE)


class Sensor(Node):
    def __init__(self, args: argparse.Namespace) -> None:
        super().__init__("distance_sensor")
        self.published = 0
        self.waited = False
        self._pub = self.create_publisher(DistanceMeasurement, "distance_status", RELIABLE)
        self.create_timer(1.0 / args.rate, self._tick)

    def _tick(self) -> None:
        if self._pub.get_subscription_count() == 0:
            if not self.waited:
                self.get_logger().info("waiting for a subscriber on distance_status")
            self.waited = True
            return
        distance = 0.2 + (self.published % 10) * 0.35
        self._pub.publish(DistanceMeasurement(distance=distance, classification=int(classify_distance(distance))))
        self.published += 1

    def summary(self) -> dict[str, Any]:
        return {"node": self.get_name(), "published": self.published}


if __name__ == "__main__":
    parser = argparse.ArgumentParser()
    parser.add_argument("--rate", type=float, default=20.0)
    raise SystemExit(node_process(parser, Sensor))
