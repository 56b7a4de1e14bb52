"""A stand-in for a LiDAR driver that no one here wrote: LaserScans on `scan`, best-effort.

Shaped like the drivers the cell meets (many LiDAR drivers and simulator bridges):
best-effort, volatile, depth 1, every scan stamped with the node's own clock's
now() (wall time), on its own timer; it is not a member of the lockstep run.
--reliable makes it sick_safetyscanners2 (reliable, volatile, depth 1); --ahead S
stamps every scan S seconds ahead of its clock (a driver whose clock is wrong).
The beams are the laser twin's (config/cell.yaml).  Once it has --subscribers
subscribers (default 1) it sends --background scans of an empty cell (the
classifier learns its contour from the first ones), then an object --object-at
metres in front of it.
"""

from __future__ import annotations

import argparse
import math
from pathlib import Path
from typing import Any

from rclpy.duration import Duration
from rclpy.node import Node
from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy
from sensor_msgs.msg import LaserScan

from cobot_safety.sim.spin import node_process
from cobot_twin.core.config.cell import load_cell_config

CELL_FILE = Path(__file__).resolve().parents[3] / "config" / "cell.yaml"
BACKGROUND_M = 4.0  # the fence, everywhere
OBJECT_HALF_WIDTH = 0.1  # rad: a person's legs at 1 m


class BestEffortScanner(Node):
    def __init__(self, args: argparse.Namespace) -> None:
        super().__init__("best_effort_scanner")
        self.laser = load_cell_config(CELL_FILE).laser
        self.args = args
        self.stamps: list[float] = []  # of every scan sent, for the tests to find in the bag
        self.after_match = 0
        reliability = ReliabilityPolicy.RELIABLE if args.reliable else ReliabilityPolicy.BEST_EFFORT
        qos = QoSProfile(depth=1, history=HistoryPolicy.KEEP_LAST, reliability=reliability,
                         durability=DurabilityPolicy.VOLATILE)
        self._pub = self.create_publisher(LaserScan, "scan", qos)
        self.create_timer(1.0 / args.rate, self._tick)

    def _ranges(self, intruding: bool) -> list[float]:
        ranges = [BACKGROUND_M] * self.laser.rays
        if intruding:
            middle = self.laser.rays // 2
            half = max(1, round(OBJECT_HALF_WIDTH / self.laser.increment))
            for i in range(middle - half, middle + half + 1):
                ranges[i] = self.args.object_at
        return ranges

    def _tick(self) -> None:
        if self._pub.get_subscription_count() >= self.args.subscribers:
            self.after_match += 1
        laser = self.laser
        scan = LaserScan()
        ahead = Duration(nanoseconds=round(self.args.ahead * 1e9))
        scan.header.stamp = (self.get_clock().now() + ahead).to_msg()
        scan.header.frame_id = laser.frame_id
        scan.angle_min = laser.heading - laser.field_of_view / 2
        scan.angle_max = laser.heading + laser.field_of_view / 2
        scan.angle_increment = laser.increment
        scan.scan_time = 1.0 / self.args.rate
        scan.range_min, scan.range_max = laser.range_min, laser.range_max
        scan.ranges = self._ranges(self.after_match > self.args.background)
        self._pub.publish(scan)
        self.stamps.append(scan.header.stamp.sec + scan.header.stamp.nanosec * 1e-9)

    def summary(self) -> dict[str, Any]:
        return {"node": self.get_name(), "published": len(self.stamps), "stamps": self.stamps, "beams": self.laser.rays,
                "angle_span": math.degrees(self.laser.field_of_view)}


if __name__ == "__main__":
    parser = argparse.ArgumentParser()
    parser.add_argument("--rate", type=float, default=25.0, help="scans per second of wall time")
    parser.add_argument("--background", type=int, default=25, help="scans of the empty cell after the first match")
    parser.add_argument("--reliable", action="store_true", help="offer reliable delivery, as sick_safetyscanners2 does")
    parser.add_argument("--object-at", type=float, default=1.0, help="the object's distance [m]")
    parser.add_argument("--subscribers", type=int, default=1,
                        help="count the background scans from when this many subscribers are matched")
    parser.add_argument("--ahead", type=float, default=0.0, help="stamp the scans this many seconds ahead [s]")
    raise SystemExit(node_process(parser, BestEffortScanner))
