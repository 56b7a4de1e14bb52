"""range_classifier: turns any LaserScan into a DistanceMeasurement (far, near, close).

It reads nothing but the scans, so a real safety scanner's driver can replace
the laser twin without a change here.  Its thresholds are ROS parameters
(``near``, ``close``, ``reference_scans``, ``reference_tolerance``; defaults
from config/nodes.yaml).
"""

from __future__ import annotations

import argparse
from typing import Any

from cobot_msgs.msg import DistanceMeasurement
from sensor_msgs.msg import LaserScan

from cobot_safety.config.folder import ConfigFolder
from cobot_safety.interface.topics import Channel, Device
from cobot_safety.node_common import add_common, fill
from cobot_safety.perception.core import RangeClassifier
from cobot_safety.qos import DEVICE_QOS
from cobot_safety.sim.core import LiveTiming, NodeCore, StepInfo
from cobot_safety.sim.hosting import hosted_process
from cobot_safety.sim.parameters import COUNT, POSITIVE, ParameterError
from cobot_safety.sim.protocol import Phase


class RangeClassifierNode(NodeCore):
    phase = Phase.PERCEPTION

    default_name = "range_classifier"

    def __init__(self, args: argparse.Namespace, host: Any) -> None:
        super().__init__(host)
        self.setup = setup = ConfigFolder.shared(args.config)
        rc = setup.nodes.range_classifier
        near = self.parameter("near", rc.near, POSITIVE, "m: an object closer than this is near")
        close = self.parameter("close", rc.close, POSITIVE, "m: an object closer than this is close (below near)")
        if not close < near:
            raise ParameterError(self.get_name(), "close", f"a number below near ({near:g})", close)
        scans = self.parameter("reference_scans", rc.reference_scans, COUNT,
                               "the first scans teach the background contour (nobody may be in the cell)")
        tolerance = self.parameter("reference_tolerance", rc.reference_tolerance, POSITIVE,
                                   "m: a return this close to the background contour is background")
        self.core = RangeClassifier(near, close, scans, tolerance)
        self.out = self.publisher(DistanceMeasurement, setup.topic(Channel.DISTANCE))
        self.t_scan = self.subscription(LaserScan, setup.topic(Device.SCAN), qos=DEVICE_QOS)
        self.sensor_id = args.sensor_id
        self.last: int | None = None
        self.changed_steps: list[int] = []  # steps in which the classification changed (for the benchmarks)

    def live_timing(self) -> LiveTiming:
        return LiveTiming(on_arrival=True)  # every scan, as it comes

    def on_step(self, step: StepInfo, inbox: Any) -> None:
        for scan in inbox.all(self.t_scan):
            m = self.core.classify(scan.ranges, scan.angle_min, scan.angle_increment)
            if m is None:
                continue
            msg = fill(DistanceMeasurement(), scan.header.stamp, sensor_id=self.sensor_id, distance=m.distance,
                       bearing=m.bearing, classification=int(m.classification), near_threshold=self.core.near,
                       close_threshold=self.core.close)
            msg.header.frame_id = scan.header.frame_id
            self.out.publish(msg)
            if int(m.classification) != self.last:
                self.last = int(m.classification)
                self.changed_steps.append(step.step)

    def summary(self) -> dict[str, Any]:
        return {"changed_steps": self.changed_steps}


NODE = RangeClassifierNode


def build_parser() -> argparse.ArgumentParser:
    parser = add_common(argparse.ArgumentParser(description=__doc__.splitlines()[0]))
    parser.add_argument("--sensor-id", default="laser_scanner")
    return parser


def main(argv: list[str] | None = None) -> int:
    return hosted_process(build_parser(), RangeClassifierNode, argv)


if __name__ == "__main__":
    raise SystemExit(main())
