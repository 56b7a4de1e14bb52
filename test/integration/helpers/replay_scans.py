"""A stand-in for the laser scanner: replays the LaserScans of a recorded bag, step by step.

It joins the lockstep run as a member of the sensors' phase (run_graph
--without laser_scanner --member NAME) and publishes, at every step, the scan
the bag holds for that sim time.
"""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import Any

from rclpy.serialization import deserialize_message
from sensor_msgs.msg import LaserScan

from cobot_safety.sim.core import NodeCore, StepInfo
from cobot_safety.sim.hosting import hosted_process
from cobot_safety.sim.protocol import Phase


class ScanReplay(NodeCore):
    phase = Phase.SENSORS
    default_name = "scan_replay"

    def __init__(self, args: argparse.Namespace, host: Any) -> None:
        super().__init__(host)
        from rosbags.rosbag2 import Reader

        self.scans: dict[int, bytes] = {}
        with Reader(Path(args.bag)) as reader:
            for connection, stamp, raw in reader.messages():
                if connection.topic == "/" + args.topic.lstrip("/"):
                    self.scans[round(stamp / 1e6)] = bytes(raw)
        self.out = self.publisher(LaserScan, args.topic)
        self.replayed = 0

    def on_step(self, step: StepInfo, inbox: Any) -> None:
        raw = self.scans.get(round(step.stamp_s * 1e3))
        if raw is not None:
            self.out.publish(deserialize_message(raw, LaserScan))
            self.replayed += 1

    def summary(self) -> dict[str, Any]:
        return {"replayed": self.replayed, "available": len(self.scans)}


if __name__ == "__main__":
    parser = argparse.ArgumentParser()
    parser.add_argument("--bag", required=True)
    parser.add_argument("--topic", default="scan")
    raise SystemExit(hosted_process(parser, ScanReplay))
