"""A small node for the launcher tests: answers every DistanceMeasurement with a
SafetyModeRequest (FAR -> NORMAL, NEAR -> SSMON, CLOSE -> SRMST, a toy mapping)."""

from __future__ import annotations

import argparse
from typing import Any

from cobot_msgs.msg import DistanceMeasurement, SafetyModeRequest
from rclpy.node import Node
from rclpy.qos import QoSProfile, ReliabilityPolicy

from cobot_safety.encodings import DistanceClass, SafetyMode
from cobot_safety.sim.spin import node_process

RELIABLE = QoSProfile(depth=50, reliability=ReliabilityPolicy.RELIABLE)
MODE = {DistanceClass.FAR: SafetyMode.NORMAL, DistanceClass.NEAR: SafetyMode.SSMON, DistanceClass.CLOSE: SafetyMode.SRMST}


class Listener(Node):
    def __init__(self, args: argparse.Namespace) -> None:
        super().__init__("mode_listener")
        self.received = 0
        self._pub = self.create_publisher(SafetyModeRequest, "safety_mode_request", RELIABLE)
        self.create_subscription(DistanceMeasurement, "distance_status", self._on_distance, RELIABLE)

    def _on_distance(self, msg: DistanceMeasurement) -> None:
        self.received += 1
        self._pub.publish(SafetyModeRequest(mode=int(MODE[DistanceClass(msg.classification)]), requester=self.get_name()))

    def summary(self) -> dict[str, Any]:
        return {"node": self.get_name(), "received": self.received}


if __name__ == "__main__":
    raise SystemExit(node_process(argparse.ArgumentParser(), Listener))
