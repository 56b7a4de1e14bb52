"""ur_location: the robot's location (RegionEvent on robot/region) from what the UR driver publishes.

The region of config/cell.yaml where the TCP pose (tcp_pose_broadcaster) is when a motion ends
(regions.py): the joints (joint_states) at the last point of the trajectory sent to the driver, or
the motion cut short (the robot's safety mode SAFEGUARD_STOP, an activity that is not a motion).

A node of its own, not the ur_adapter's: in the lockstep it runs in the sensors phase, right after
the robot, so that the location of a motion's end is seen in the same step as the robot's
activity, as with the twin's direct face (the adapter acts after the controllers).  Live it runs
on a timer: a location needs no turn per joint state.
``python -m cobot_safety.ur_adapter.location [--live] [--config DIR] [--ur-config FILE]``.
"""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import Any

from cobot_msgs.msg import ActivityStatus, RegionEvent
from geometry_msgs.msg import PoseStamped
from sensor_msgs.msg import JointState
from trajectory_msgs.msg import JointTrajectory
from ur_dashboard_msgs.msg import SafetyMode as UrSafetyMode

from cobot_safety.config.folder import ConfigFolder
from cobot_safety.encodings import Activity, Region
from cobot_safety.interface.topics import Channel
from cobot_safety.node_common import add_common, fill
from cobot_safety.qos import DEVICE_QOS, UR_LATCHED_QOS
from cobot_safety.sim.core import LiveTiming, NodeCore, StepInfo
from cobot_safety.sim.hosting import hosted_process
from cobot_safety.sim.protocol import Phase
from cobot_safety.ur_adapter.regions import RegionTracker, load_robot_regions
from cobot_safety.ur_adapter.status import UrSafety
from cobot_safety.ur_adapter.wiring import load_ur_config

MOTIONS = (Activity.EXCH_WRKP, Activity.WELDING)  # the robot's activities that move it (any other cuts a motion)
LIVE_RATE_HZ = 50.0


class UrLocationNode(NodeCore):
    default_name = "ur_location"
    phase = Phase.SENSORS

    def __init__(self, args: argparse.Namespace, host: Any) -> None:
        super().__init__(host)
        setup = ConfigFolder.shared(args.config)
        self.config = config = load_ur_config(args.ur_config or setup.ur_file, setup.safety_modes_file)
        self.tracker = RegionTracker(load_robot_regions(setup.geometry_file), config.motion_end_tolerance)
        t, d = setup.topic, config.driver
        self.region = self.publisher(RegionEvent, t(Channel.ROBOT_REGION))
        # a trajectory (sent in the previous step) before the joint states that already follow it
        self.t_trajectory = self.subscription(JointTrajectory, d.joint_trajectory, qos=DEVICE_QOS)
        self.t_pose = self.subscription(PoseStamped, d.tcp_pose, qos=DEVICE_QOS)
        self.t_joints = self.subscription(JointState, d.joint_states, qos=DEVICE_QOS)
        self.t_safety = self.subscription(UrSafetyMode, d.safety_mode, qos=UR_LATCHED_QOS)
        self.t_activity = self.subscription(ActivityStatus, t(Channel.ROBOT_STATUS))
        self.events = 0

    def live_timing(self) -> LiveTiming:
        return LiveTiming(rate_hz=self.live_rate(LIVE_RATE_HZ))

    def on_step(self, step: StepInfo, inbox: Any) -> None:
        for topic, msg in inbox.everything():
            self._publish(self._arrived(topic, msg))

    def _arrived(self, topic: str, msg: Any) -> list[tuple[Region, bool]]:
        tracker = self.tracker
        if topic == self.t_trajectory:
            if msg.points:
                tracker.trajectory(list(msg.joint_names), list(msg.points[-1].positions))
            return []
        if topic == self.t_pose:
            p = msg.pose.position
            return tracker.pose((p.x, p.y, p.z))
        if topic == self.t_joints:
            return tracker.joints(list(msg.name), list(msg.position))
        if topic == self.t_safety and int(msg.mode) == UrSafety.SAFEGUARD_STOP:
            return tracker.ended()
        if topic == self.t_activity and Activity(msg.activity) not in MOTIONS:
            return tracker.ended()
        return []

    def _publish(self, events: list[tuple[Region, bool]]) -> None:
        for region, entered in events:
            self.events += 1
            self.region.publish(fill(RegionEvent(), self.stamp(), body_id=self.config.robot_id, region=int(region),
                                     entered=entered))

    def summary(self) -> dict[str, Any]:
        return {"region": self.tracker.region.name if self.tracker.region is not None else None,
                "region_events": self.events}


NODE = UrLocationNode


def build_parser() -> argparse.ArgumentParser:
    parser = add_common(argparse.ArgumentParser(description=__doc__.splitlines()[0]))
    parser.add_argument("--ur-config", type=Path, default=None, help="the wiring file (default: the folder's ur.yaml)")
    return parser


def main(argv: list[str] | None = None) -> int:
    return hosted_process(build_parser(), UrLocationNode, argv)


if __name__ == "__main__":
    raise SystemExit(main())
