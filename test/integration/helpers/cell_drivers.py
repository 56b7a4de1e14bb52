"""Stand-ins for the drivers of a real cell that no one here wrote, for `cobot_safety.deploy`.

- a safety laser scanner shaped like sick_safetyscanners2: LaserScan on `scan`, reliable,
  volatile, depth 1, 551 beams over 270 degrees, stamped with this node's now() (wall time),
  25 scans a second;
- the light curtain's PLC bridge: LightGateTrigger on `cell/light_barrier`, not broken, 5 Hz;
- the welder's controller: the welder idle (ActivityStatus on `welder/status`), 1 Hz;
- the reset button: pressed while the controller holds a protective stop (it stops the cell
  when the sensors are silent at its start) and the cell is clear;
- the cell's process control: one request that the robot exchange workpieces (so the robot
  works and a person near it is a hazard the controller must answer).

It waits until the deployed nodes are subscribed, sends background scans of the empty cell
until the classifier has learned it, the cell is reset and the robot works, then sends ONE scan with a person
at --object-at metres and holds the next scan until the safety controller's decision arrives
(or --hold seconds, less than the sensor timeout, so that only this scan can have caused
it), then a few more intrusion scans.  Its summary (JSON) says what it sent and saw.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
import time
from pathlib import Path

import rclpy
from cobot_msgs.msg import (
    ActivityStatus,
    DistanceMeasurement,
    LightGateTrigger,
    OperatorNotification,
    RiskState,
    RobotModeRequest,
    SafetyModeRequest,
)
from diagnostic_msgs.msg import DiagnosticArray
from rclpy.duration import Duration
from rclpy.node import Node
from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy
from sensor_msgs.msg import LaserScan

from cobot_safety.encodings import Activity, NotificationChannel, NotificationSignal, SafetyMode
from cobot_safety.qos import STATUS_QOS
from cobot_safety.sim.wire import PAYLOAD_QOS, from_time_msg

BEAMS = 551
FIELD_OF_VIEW = math.radians(270.0)
BACKGROUND_M = 4.0
OBJECT_HALF_BEAMS = 10  # about 0.17 rad: a person's legs at 1 m
SCAN_RATE_HZ = 25.0
HEARTBEATS_WHEN_READY = 3  # risk states after the cell was ready: the controller has seen it too
RESET_EVERY = 5  # scans between presses of the reset button, until the protective stop is lifted
AFTER_INTRUSION = 5  # intrusion scans sent after the first
ROBOT_TOPICS = ("/robot/status", "/robot/region", "/safety/mode_status")  # the robot's, which the verification reads


class CellDrivers(Node):
    def __init__(self, args: argparse.Namespace) -> None:
        super().__init__("cell_drivers")
        self.args = args
        sick = QoSProfile(depth=1, history=HistoryPolicy.KEEP_LAST, reliability=ReliabilityPolicy.RELIABLE,
                          durability=DurabilityPolicy.VOLATILE)
        self.scan_pub = self.create_publisher(LaserScan, args.scan_topic, sick)
        self.gate_pub = self.create_publisher(LightGateTrigger, args.curtain_topic, 10)
        self.process_pub = self.create_publisher(RobotModeRequest, "robot/mode_request", PAYLOAD_QOS)
        self.reset_pub = self.create_publisher(OperatorNotification, "cell/reset", PAYLOAD_QOS)
        self.welder_pub = self.create_publisher(ActivityStatus, "welder/status", PAYLOAD_QOS)
        self.create_subscription(RiskState, "safety/risk_state", self._risk, PAYLOAD_QOS)
        self.create_subscription(SafetyModeRequest, "safety/mode_request", self._mode_request, PAYLOAD_QOS)
        self.create_subscription(ActivityStatus, "robot/status", self._robot, PAYLOAD_QOS)
        # latched, published only on change: a volatile reader that matched after the robot's last change
        # would never learn the mode in force
        self.create_subscription(SafetyModeRequest, "safety/mode_status", self._robot_mode, STATUS_QOS)
        self.create_subscription(DistanceMeasurement, "cell/distance", self._distance, PAYLOAD_QOS)
        self.judging = not args.monitored  # with deploy --monitor: the monitor has published its first diagnostics
        if args.monitored:
            self.create_subscription(DiagnosticArray, "/diagnostics", self._diagnostics, PAYLOAD_QOS)
        self.scans: list[float] = []  # stamps of every scan sent
        self.intrusion_stamp: float | None = None
        self.intrusion_sent_at: float | None = None
        self.decision: dict | None = None
        self.classified: list[tuple[float, int]] = []  # (scan stamp, classification) of every measurement
        # the robot's activity: it publishes its status only on change, and not latched, so its first one
        # (exchanging workpieces, the model's initial activity) is lost when this node matched late; until a
        # status says otherwise it is the initial one, as the safety controller assumes too
        self.working = True
        self.robot_mode: int | None = None  # the safety mode the robot reports
        self.enforced: int | None = None  # the safety mode the controller's risk state says it enforces
        self.ready_at: int | None = None  # risk states heard when the cell was ready for the intrusion
        self.risk_states = 0
        self.resets = 0
        self.ticks = 0
        self.requested = False
        self.matched = False
        self.after = 0
        self.done = False
        self.create_timer(1.0 / SCAN_RATE_HZ, self._tick)
        self.create_timer(0.2, self._gate)
        self.create_timer(1.0, self._welder)

    # ------------------------------------------------------------ what the cell hears
    def _risk(self, msg: RiskState) -> None:
        self.risk_states += 1
        self.enforced = int(msg.safety_mode)
        phases = dict(zip(msg.factor_names, msg.phases, strict=True))
        if self.intrusion_stamp is not None and self.decision is None and phases.get("HS", RiskState.INACT) != RiskState.INACT:
            self._decided("risk_state", from_time_msg(msg.header.stamp), f"HS phase {phases['HS']}")

    def _mode_request(self, msg: SafetyModeRequest) -> None:
        if self.intrusion_stamp is not None and self.decision is None and msg.requester == "safety_controller":
            self._decided("safety/mode_request", from_time_msg(msg.header.stamp), f"mode {msg.mode}: {msg.reason}")

    def _decided(self, topic: str, stamp: float, what: str) -> None:
        assert self.intrusion_sent_at is not None
        self.decision = {"topic": topic, "stamp": stamp, "what": what, "scans_sent_before": len(self.scans),
                         "after_s": time.monotonic() - self.intrusion_sent_at}

    def _robot(self, msg: ActivityStatus) -> None:
        self.working = msg.activity == int(Activity.EXCH_WRKP)

    def _robot_mode(self, msg: SafetyModeRequest) -> None:
        self.robot_mode = int(msg.mode)

    def _distance(self, msg: DistanceMeasurement) -> None:
        self.classified.append((from_time_msg(msg.header.stamp), int(msg.classification)))

    # ------------------------------------------------------------ what the cell says
    def _gate(self) -> None:
        if self.matched:
            msg = LightGateTrigger(gate_id="workbench_curtain", broken=False, beams_broken=0, beam_count=16)
            msg.header.stamp = self.get_clock().now().to_msg()
            self.gate_pub.publish(msg)

    def _welder(self) -> None:
        if self.matched:
            msg = ActivityStatus(actor_id="welder", activity=int(Activity.IDLE))
            msg.header.stamp = self.get_clock().now().to_msg()
            self.welder_pub.publish(msg)

    def _tick(self) -> None:
        if not self.matched:
            # the classifier and the recorder read the scans; the controller and the recorder the
            # curtain and the welder; the robot the process requests
            self.matched = (self.scan_pub.get_subscription_count() >= 2 and self.gate_pub.get_subscription_count() >= 2
                            and self.welder_pub.get_subscription_count() >= 2
                            and self.process_pub.get_subscription_count() >= 1)
            if self.matched:
                self._welder()
            return
        self.ticks += 1
        learned = len(self.classified) > 0  # the classifier measures once it has learned the background
        normal = self.enforced == int(SafetyMode.NORMAL)
        if learned and not normal and self.ticks % RESET_EVERY == 0:
            self.reset_pub.publish(OperatorNotification(channel=int(NotificationChannel.CELL), requester="cell_drivers",
                                                        signal=int(NotificationSignal.RESET_CTR), text="reset pressed"))
            self.resets += 1
        if learned and normal and not self.requested:
            self.process_pub.publish(RobotModeRequest(requested_activity=int(Activity.EXCH_WRKP),
                                                      requester="process_controller", reason="cell_drivers"))
            self.requested = True
        if (self.ready_at is None and learned and self.working and normal and self.robot_mode == int(SafetyMode.NORMAL)
                and self._recorded(ROBOT_TOPICS) and self.judging):
            self.ready_at = self.risk_states
        ready = self.ready_at is not None and self.risk_states >= self.ready_at + HEARTBEATS_WHEN_READY
        if not ready:
            self._scan(intruding=False)
        elif self.intrusion_stamp is None:
            self.intrusion_stamp = self._scan(intruding=True)
            self.intrusion_sent_at = time.monotonic()
        elif self.decision is None and time.monotonic() - self.intrusion_sent_at < self.args.hold:
            return  # hold the next scan: only the first intrusion scan may cause the decision
        elif self.after < AFTER_INTRUSION:
            self._scan(intruding=True)
            self.after += 1
        else:
            self.done = True

    def _diagnostics(self, _msg: DiagnosticArray) -> None:
        """The monitor publishes diagnostics only once it judges (every publisher it sees is matched): an
        intrusion before that would be judged by the offline verification alone."""
        self.judging = True

    def _recorded(self, topics: tuple[str, ...]) -> bool:
        """The recorder has subscribed to ``topics``: the robot (started on its own) may appear after the
        recorder's first look at the graph."""
        return all(any(info.node_name == "snooper" for info in self.get_subscriptions_info_by_topic(t)) for t in topics)

    def _scan(self, intruding: bool) -> float:
        scan = LaserScan()
        scan.header.stamp = self.get_clock().now().to_msg()
        scan.header.frame_id = "laser"
        scan.angle_min, scan.angle_max = -FIELD_OF_VIEW / 2, FIELD_OF_VIEW / 2
        scan.angle_increment = FIELD_OF_VIEW / (BEAMS - 1)
        scan.scan_time = 1.0 / SCAN_RATE_HZ
        scan.range_min, scan.range_max = 0.05, 40.0
        ranges = [BACKGROUND_M] * BEAMS
        if intruding:
            middle = BEAMS // 2
            ranges[middle - OBJECT_HALF_BEAMS:middle + OBJECT_HALF_BEAMS + 1] = [self.args.object_at] * (2 * OBJECT_HALF_BEAMS + 1)
        scan.ranges = ranges
        self.scan_pub.publish(scan)
        stamp = from_time_msg(scan.header.stamp)
        self.scans.append(stamp)
        return stamp

    def summary(self) -> dict:
        return {"scans": self.scans, "beams": BEAMS, "intrusion_stamp": self.intrusion_stamp, "decision": self.decision,
                "classified": self.classified, "requested": self.requested, "resets": self.resets, "done": self.done}


def main() -> int:
    parser = argparse.ArgumentParser()
    parser.add_argument("--object-at", type=float, default=1.0, help="the person's distance from the scanner [m]")
    parser.add_argument("--hold", type=float, default=0.5, help="longest wait for the decision [s], below sensor_timeout")
    parser.add_argument("--timeout", type=float, default=20.0, help="give up after this long [s]")
    parser.add_argument("--scan-topic", default="scan", help="where the scanner driver publishes")
    parser.add_argument("--curtain-topic", default="cell/light_barrier", help="where the PLC bridge publishes")
    parser.add_argument("--summary", type=Path, required=True)
    parser.add_argument("--monitored", action="store_true",
                        help="deploy --monitor: hold the intrusion until the monitor publishes its diagnostics")
    args = parser.parse_args()
    rclpy.init()
    node = CellDrivers(args)
    deadline = time.monotonic() + args.timeout
    try:
        while not node.done and time.monotonic() < deadline:
            rclpy.spin_once(node, timeout_sec=0.01)
        node.scan_pub.wait_for_all_acked(Duration(seconds=2))
    finally:
        args.summary.write_text(json.dumps(node.summary()))
        node.destroy_node()
        rclpy.try_shutdown()
    return 0 if node.done else 1


if __name__ == "__main__":
    sys.exit(main())
