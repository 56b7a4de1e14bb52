"""Demo node: publishes DistanceMeasurement from a synthetic approach profile
and counts the SafetyModeRequest answers it gets back.

It publishes only once a subscriber is matched, so that the run's counts
compare what was sent with what was received, not what discovery lost.
"""

from __future__ import annotations

import argparse
import math
from collections import Counter
from typing import Any

from cobot_msgs.msg import DistanceMeasurement, SafetyModeRequest
from rclpy.node import Node
from rclpy.qos import QoSProfile, ReliabilityPolicy

from cobot_safety.demo.logic import approach_profile
from cobot_safety.demo.topics import DISTANCE_TOPIC, SAFETY_MODE_REQUEST_TOPIC
from cobot_safety.encodings import (
    DEFAULT_CLOSE_THRESHOLD_M,
    DEFAULT_NEAR_THRESHOLD_M,
    DistanceClass,
    SafetyMode,
    classify_distance,
)
from cobot_safety.node_main import run_node

RELIABLE = QoSProfile(depth=50, reliability=ReliabilityPolicy.RELIABLE)


class DistanceSensor(Node):
    def __init__(self, args: argparse.Namespace) -> None:
        super().__init__("distance_sensor")
        if not args.rate > 0:
            raise ValueError(f"expected --rate > 0 Hz, found {args.rate}")
        self._args = args
        self._ticks_per_period = max(2, round(args.rate * args.period))
        self._tick = 0
        self._published: Counter[str] = Counter()
        self._answers: Counter[str] = Counter()
        self._waiting_ticks = 0
        self._pub = self.create_publisher(DistanceMeasurement, DISTANCE_TOPIC, RELIABLE)
        self.create_subscription(
            SafetyModeRequest, SAFETY_MODE_REQUEST_TOPIC, self._on_answer, RELIABLE
        )
        self.create_timer(1.0 / args.rate, self._on_tick)

    def _on_tick(self) -> None:
        if self._pub.get_subscription_count() == 0:
            if self._waiting_ticks == 0:
                self.get_logger().info(f"waiting for a subscriber on {DISTANCE_TOPIC}")
            self._waiting_ticks += 1
            return
        distance = approach_profile(self._tick, self._ticks_per_period)
        self._tick += 1
        cls = classify_distance(distance, self._args.near, self._args.close)
        msg = DistanceMeasurement()
        msg.header.stamp = self.get_clock().now().to_msg()
        msg.header.frame_id = self._args.sensor_id
        msg.sensor_id = self._args.sensor_id
        msg.distance = distance
        msg.bearing = 0.0
        msg.classification = int(cls)
        msg.near_threshold = self._args.near
        msg.close_threshold = self._args.close
        self._pub.publish(msg)
        self._published[cls.name] += 1

    def _on_answer(self, msg: SafetyModeRequest) -> None:
        self._answers[SafetyMode(msg.mode).name] += 1

    def summary(self) -> dict[str, Any]:
        return {
            "node": self.get_name(),
            "published": sum(self._published.values()),
            "published_by_class": {c.name: self._published[c.name] for c in DistanceClass},
            "answers": sum(self._answers.values()),
            "answers_by_mode": dict(self._answers),
            "ticks_waiting_for_subscriber": self._waiting_ticks,
        }


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rate", type=float, default=20.0, help="publish rate [Hz]")
    parser.add_argument(
        "--period",
        type=float,
        default=3.0,
        help="seconds for one approach and retreat of the synthetic person",
    )
    parser.add_argument("--sensor-id", default="range_finder_0")
    parser.add_argument(
        "--near", type=float, default=DEFAULT_NEAR_THRESHOLD_M, help="near threshold [m]"
    )
    parser.add_argument(
        "--close", type=float, default=DEFAULT_CLOSE_THRESHOLD_M, help="close threshold [m]"
    )
    return parser


def main(argv: list[str] | None = None) -> int:
    parser = build_parser()

    def make(args: argparse.Namespace) -> DistanceSensor:
        # Validate the thresholds before any ROS entity exists.
        classify_distance(math.inf, args.near, args.close)
        return DistanceSensor(args)

    return run_node(parser, make, argv)


if __name__ == "__main__":
    raise SystemExit(main())
