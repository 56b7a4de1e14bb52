"""The two outside processes of bench_live_latency: a stand-in for the sensing nodes, and a watcher.

    python live_latency_probes.py sensor --summary FILE [--toggle-hz 5]
    python live_latency_probes.py watcher --summary FILE

The sensor replaces both sensing nodes of the live graph (run_graph --without
range_classifier --without light_barrier) and publishes what they would,
shaped like them (reliable, the twins' payload QoS, ROS-time stamps): the
range classifier's DistanceMeasurement on cell/distance, flipped between far
(4.0 m) and near (1.0 m) at --toggle-hz once it has heard the controller's
risk state (the run has started), and the light barrier's LightGateTrigger on
cell/light_barrier, always clear.  Why both: the twin operator's own
readings, mixed with the flips, make observations the model never reaches
(the barrier broken at the bench while the scanner sees someone in the cell),
and on those the controller's supervisor stops the cell for good.  Both
readings are repeated as a heartbeat (the controller's sensor watchdog trips
after sensor_timeout of silence).  Every flip is timed with time.monotonic()
right before publish.

The watcher, in a process of its own, times with time.monotonic() the arrival of
every request the controller publishes on its command channels, and of every
risk state whose content changed.  CLOCK_MONOTONIC is one clock for the whole
machine, so the two processes' times compare.  Both write their times as JSON
when they are stopped (SIGINT/SIGTERM).
"""

from __future__ import annotations

import argparse
import time
from typing import Any

from cobot_msgs.msg import DistanceMeasurement, LightGateTrigger, RiskState
from rclpy.node import Node

from cobot_safety.config.folder import ConfigFolder
from cobot_safety.controller.node import message_class
from cobot_safety.interface.topics import Channel, Device
from cobot_safety.sim.spin import node_process
from cobot_safety.sim.wire import PAYLOAD_QOS
from cobot_twin.core.config.folder import TwinFolder

REQUEST_CHANNELS = (Channel.ROBOT_REQUEST, Channel.WELDER_REQUEST, Channel.MODE_REQUEST,
                    Channel.CELL_NOTIFICATION_REQUEST, Channel.WORKBENCH_NOTIFICATION_REQUEST)
FAR_M, NEAR_M = 4.0, 1.0


class StandInSensor(Node):
    """Publishes the range classifier's and the light barrier's readings: someone walks in and out, the barrier stays clear."""

    def __init__(self, args: argparse.Namespace) -> None:
        super().__init__("stand_in_sensors")
        setup = ConfigFolder.shared()
        self.geometry = TwinFolder.shared().geometry
        self.distance = self.create_publisher(DistanceMeasurement, setup.topic(Channel.DISTANCE), PAYLOAD_QOS)
        self.barrier = self.create_publisher(LightGateTrigger, setup.topic(Channel.LIGHT_BARRIER), PAYLOAD_QOS)
        self.create_subscription(RiskState, setup.topic(Device.RISK_STATE), self._risk_state, PAYLOAD_QOS)
        self.settle_s = args.settle
        self.started_at: float | None = None
        self.near = False
        self.flips: list[tuple[float, bool]] = []  # (monotonic time right before publish, near)
        self.sent = 0
        self.create_timer(1.0 / args.heartbeat_hz, self._heartbeat)
        self.create_timer(1.0 / args.toggle_hz, self._toggle)

    def _risk_state(self, _msg: RiskState) -> None:
        if self.started_at is None:
            self.started_at = time.monotonic()

    def _measurement(self) -> DistanceMeasurement:
        msg = DistanceMeasurement(sensor_id="laser_scanner", distance=NEAR_M if self.near else FAR_M,
                                  classification=DistanceMeasurement.NEAR if self.near else DistanceMeasurement.FAR,
                                  near_threshold=DistanceMeasurement.DEFAULT_NEAR_THRESHOLD,
                                  close_threshold=DistanceMeasurement.DEFAULT_CLOSE_THRESHOLD)
        msg.header.stamp = self.get_clock().now().to_msg()
        msg.header.frame_id = "laser"
        return msg

    def _heartbeat(self) -> None:
        gate = LightGateTrigger(gate_id=self.geometry.barrier_id, broken=False, beams_broken=0,
                                beam_count=len(self.geometry.barrier_heights))
        gate.header.stamp = self.get_clock().now().to_msg()
        self.barrier.publish(gate)
        self.distance.publish(self._measurement())
        self.sent += 2

    def _toggle(self) -> None:
        if self.started_at is None or time.monotonic() - self.started_at < self.settle_s:
            return
        self.near = not self.near
        msg = self._measurement()
        self.flips.append((time.monotonic(), self.near))
        self.distance.publish(msg)
        self.sent += 1

    def summary(self) -> dict[str, Any]:
        return {"flips": self.flips, "sent": self.sent}


class Watcher(Node):
    """Times the arrival of the controller's requests and of its risk-state changes."""

    def __init__(self, _args: argparse.Namespace) -> None:
        super().__init__("latency_watcher")
        setup = ConfigFolder.shared()
        self.requests: list[tuple[float, str, str]] = []  # (monotonic arrival, topic, reason)
        self.risk_changes: list[float] = []
        self.last_risk: tuple[Any, ...] | None = None
        self.last_risk_at: float | None = None  # the controller's heartbeat: after its last one, nothing decides
        for channel in REQUEST_CHANNELS:
            topic = setup.topics[channel]
            self.create_subscription(message_class(topic.type), topic.name,
                                     lambda msg, name=topic.name: self._request(name, msg), PAYLOAD_QOS)
        self.create_subscription(RiskState, setup.topic(Device.RISK_STATE), self._risk, PAYLOAD_QOS)

    def _request(self, topic: str, msg: Any) -> None:
        now = time.monotonic()
        self.requests.append((now, topic, getattr(msg, "reason", None) or getattr(msg, "text", "")))

    def _risk(self, msg: RiskState) -> None:
        now = time.monotonic()
        self.last_risk_at = now
        content = (tuple(msg.factor_names), tuple(msg.phases), msg.safety_mode)
        if self.last_risk is not None and content != self.last_risk:
            self.risk_changes.append(now)
        self.last_risk = content

    def summary(self) -> dict[str, Any]:
        return {"requests": self.requests, "risk_changes": self.risk_changes, "last_risk_at": self.last_risk_at}


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("role", choices=("sensor", "watcher"))
    parser.add_argument("--toggle-hz", type=float, default=5.0, help="the sensor's flips per second")
    parser.add_argument("--heartbeat-hz", type=float, default=10.0,
                        help="the sensor repeats its readings (sensor_timeout is 0.6 s)")
    parser.add_argument("--settle", type=float, default=1.0,
                        help="seconds after the first risk state before the sensor flips")
    role = parser.parse_known_args()[0].role
    return node_process(parser, StandInSensor if role == "sensor" else Watcher)


if __name__ == "__main__":
    raise SystemExit(main())
