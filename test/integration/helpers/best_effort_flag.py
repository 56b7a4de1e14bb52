"""An outside node that offers a Bool topic best-effort only (a bridge that drops reliability).

Where the run's subscriptions ask for reliable delivery it cannot be matched;
the tests check that each such subscription says so, once.
"""

from __future__ import annotations

import argparse
from typing import Any

from rclpy.node import Node
from rclpy.qos import QoSProfile, ReliabilityPolicy
from std_msgs.msg import Bool

from cobot_safety.sim.spin import node_process

BEST_EFFORT = QoSProfile(depth=1, reliability=ReliabilityPolicy.BEST_EFFORT)


class BestEffortFlag(Node):
    def __init__(self, args: argparse.Namespace) -> None:
        super().__init__("best_effort_flag")
        self.published = 0
        self._pub = self.create_publisher(Bool, args.topic, BEST_EFFORT)
        self.create_timer(0.1, self._tick)

    def _tick(self) -> None:
        self._pub.publish(Bool(data=False))
        self.published += 1

    def summary(self) -> dict[str, Any]:
        return {"node": self.get_name(), "published": self.published}


if __name__ == "__main__":
    parser = argparse.ArgumentParser()
    parser.add_argument("--topic", required=True)
    raise SystemExit(node_process(parser, BestEffortFlag))
