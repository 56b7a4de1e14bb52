"""ur_adapter: the safety controller's channels onto a Universal Robots arm's ROS 2 driver.

In: safety/mode_request (the safety controller), cell/distance (ssmon), the two notification
requests, and the driver's io_states, safety_mode, speed_scaling and robot_program_running.
Out: the driver's set_speed_slider, set_io (safeguard stop, reduced mode, lamps) and the
dashboard's pause/play; safety/mode_status, cell/light_barrier and the notification statuses.
Names and wiring: config/ur.yaml.  Live (``--live``) beside the real driver, or a member of
the lockstep run in its actuate phase beside the robot twin's UR face (run_graph --robot ur), so
that its calls act in the next step, as the controller's commands do with the direct face.

The robot's location is another node's, ur_location (location.py): it runs in the lockstep's
sensors phase, right after the robot, as the twin's robot reports its location with the direct face.

The robot has no watchdog over ROS: the adapter is it.  The safety controller's risk_state (its
heartbeat) silent for timing.controller_watchdog trips the safeguard stop until the next mode
request.  ``--without-light-curtain``: the light curtain reaches the controller on its own channel
(the twin's light barrier), not through the robot's input, so the adapter does not publish it.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path
from typing import Any

from cobot_msgs.msg import (
    DistanceMeasurement,
    LightGateTrigger,
    OperatorNotification,
    RiskState,
    SafetyModeRequest,
)
from std_msgs.msg import Bool, Float64
from ur_dashboard_msgs.msg import SafetyMode as UrSafetyMode
from ur_msgs.msg import IOStates

from cobot_safety.config.folder import ConfigFolder
from cobot_safety.encodings import SafetyMode
from cobot_safety.interface.topics import Channel, Device
from cobot_safety.node_common import add_common, fill
from cobot_safety.qos import DEVICE_QOS, STATUS_QOS, UR_LATCHED_QOS
from cobot_safety.sim.core import LiveTiming, NodeCore, StepInfo
from cobot_safety.sim.hosting import hosted_process
from cobot_safety.sim.protocol import Phase
from cobot_safety.ur_adapter.actions import UrCommander
from cobot_safety.ur_adapter.calls import DriverCalls, DriverMissing, Outcome, describe
from cobot_safety.ur_adapter.status import CurtainReader, StatusReader, scaling_fraction
from cobot_safety.ur_adapter.wiring import load_ur_config

EXIT_DRIVER_MISSING = 3
SILENT_CONTROLLER = "the safety controller is silent"


class UrAdapterNode(NodeCore):
    default_name = "ur_adapter"
    phase = Phase.ACTUATE

    def __init__(self, args: argparse.Namespace, host: Any) -> None:
        super().__init__(host)
        setup = ConfigFolder.shared(args.config)
        self.config = config = load_ur_config(args.ur_config or setup.ur_file, setup.safety_modes_file)
        self.commander = UrCommander(config)
        self.status = StatusReader()
        self.curtain = CurtainReader(config.wiring.light_curtain, config.timing.heartbeat, config.timing.io_states_timeout)
        t, d = setup.topic, config.driver
        self.mode_status = self.publisher(SafetyModeRequest, t(Channel.MODE_STATUS), qos=STATUS_QOS)
        self.gate = None if args.without_light_curtain else self.publisher(LightGateTrigger, t(Channel.LIGHT_BARRIER))
        self.lamp_status = {OperatorNotification.CELL: self.publisher(OperatorNotification, t(Channel.CELL_NOTIFICATION_STATUS)),
                            OperatorNotification.WORKBENCH: self.publisher(OperatorNotification,
                                                                           t(Channel.WORKBENCH_NOTIFICATION_STATUS))}
        self.t_request = self.subscription(SafetyModeRequest, t(Channel.MODE_REQUEST))
        self.t_distance = self.subscription(DistanceMeasurement, t(Channel.DISTANCE))
        self.t_risk = self.subscription(RiskState, t(Device.RISK_STATE))
        self.heard_controller: float | None = None  # the watchdog is armed by the first heartbeat
        self.t_lamps = [self.subscription(OperatorNotification, t(Channel.CELL_NOTIFICATION_REQUEST)),
                        self.subscription(OperatorNotification, t(Channel.WORKBENCH_NOTIFICATION_REQUEST))]
        self.t_io = self.subscription(IOStates, d.io_states, qos=DEVICE_QOS)
        self.t_scaling = self.subscription(Float64, d.speed_scaling, qos=DEVICE_QOS)
        self.t_safety = self.subscription(UrSafetyMode, d.safety_mode, qos=UR_LATCHED_QOS)
        self.t_running = self.subscription(Bool, d.robot_program_running, qos=UR_LATCHED_QOS)
        self.calls = DriverCalls(host, d, config.timing.service_timeout)
        self.calls.wait_for_driver(args.startup_wait if args.startup_wait is not None else config.timing.startup_wait)
        self.failures: list[str] = []
        self._io_silent_told = False

    def live_timing(self) -> LiveTiming:
        return LiveTiming(rate_hz=self.config.timing.rate, on_arrival=True)

    def _now(self) -> float:
        return self.host.get_clock().now().nanoseconds * 1e-9  # receive time, for liveness and timeouts

    def on_step(self, step: StepInfo, inbox: Any) -> None:
        now = self._now()
        for topic, msg in inbox.everything():
            self._arrived(topic, msg, now)
        for outcome in self.calls.poll(now):
            self._settled(outcome, now)
        self._watch_controller(now)
        if step.heartbeat:
            self._heartbeat(now)
        self._report()

    def _arrived(self, topic: str, msg: Any, now: float) -> None:
        if topic == self.t_risk:
            self.heard_controller = now
        elif topic == self.t_request:
            self.calls.submit(self.commander.request(SafetyMode(msg.mode)), now)
        elif topic == self.t_distance:
            self.calls.submit(self.commander.distance(float(msg.distance)), now)
        elif topic in self.t_lamps:
            lit = msg.signal != OperatorNotification.OK
            action = self.commander.lamp(msg.channel == OperatorNotification.WORKBENCH, lit)
            self.calls.submit([action], now, done=lambda m=msg: self._lamp_confirmed(m))
        elif topic == self.t_io:
            broken = self.curtain.io_states(now, [(d.pin, bool(d.state)) for d in msg.digital_in_states])
            if self.curtain.missing_pin:
                self.get_logger().error(f"io_states has no digital input {self.curtain.pin.pin} (the light "
                                        f"curtain's, {self.config.file})", once=True)
            if broken is not None and self.gate is not None:
                self._publish_gate(broken)
            self._io_silent_told = False
        elif topic == self.t_scaling:
            self.status.scaling = scaling_fraction(float(msg.data))
        elif topic == self.t_safety:
            self.status.ur_mode = int(msg.mode)
        elif topic == self.t_running:
            self.status.running = bool(msg.data)

    def _settled(self, outcome: Outcome, now: float) -> None:
        if outcome.ok:
            return
        why = f"{describe(outcome.action)}: {outcome.why}"
        self.failures.append(why)
        self.get_logger().error(f"{why}; answering with the safeguard stop")
        self.calls.submit(self.commander.failed(outcome.action, why), now)

    def _watch_controller(self, now: float) -> None:
        silent = self.heard_controller is not None and now - self.heard_controller > self.config.timing.controller_watchdog
        if silent and self.commander.tripped != SILENT_CONTROLLER:
            self.failures.append(SILENT_CONTROLLER)
            self.get_logger().error(f"{self.t_risk} silent for more than {self.config.timing.controller_watchdog:g} s "
                                    "(the safety controller's heartbeat): the safeguard stop")
            self.calls.submit(self.commander.trip(SILENT_CONTROLLER), now)

    def _heartbeat(self, now: float) -> None:
        beat = self.curtain.tick(now)
        if beat is not None and self.gate is not None:
            self._publish_gate(beat)
        if self.curtain.last_io is not None and self.curtain.stale(now) and not self._io_silent_told:
            self._io_silent_told = True
            self.get_logger().error(f"{self.t_io} silent for more than {self.curtain.timeout:g} s: the light "
                                    "curtain's state is unknown and no longer published")

    def _publish_gate(self, broken: bool) -> None:
        self.gate.publish(fill(LightGateTrigger(), self.stamp(), gate_id=self.config.wiring.gate_id, broken=broken,
                               beams_broken=1 if broken else 0, beam_count=1))

    def _lamp_confirmed(self, request: OperatorNotification) -> None:
        publisher = self.lamp_status.get(request.channel)
        if publisher is not None:
            publisher.publish(fill(OperatorNotification(), self.stamp(), channel=request.channel, signal=request.signal,
                                   requester=self.get_name(), text=request.text))

    def _report(self) -> None:
        status = self.status.changed(self.commander.mode, self.commander.tripped)
        if status is not None:
            self.mode_status.publish(fill(SafetyModeRequest(), self.stamp(), mode=int(status.mode),
                                          requester=self.get_name(), reason=status.reason))

    def summary(self) -> dict[str, Any]:
        return {"calls": [describe(a) for a in self.calls.sent], "failures": self.failures,
                "speed_scaling": self.status.scaling}


NODE = UrAdapterNode


def build_parser() -> argparse.ArgumentParser:
    parser = add_common(argparse.ArgumentParser(description="the safety controller's channels onto the UR driver"))
    parser.add_argument("--ur-config", type=Path, default=None, help="the wiring file (default: the folder's ur.yaml)")
    parser.add_argument("--startup-wait", type=float, default=None,
                        help="seconds to wait for the driver's services (default: the wiring file's timing.startup_wait)")
    parser.add_argument("--without-light-curtain", action="store_true",
                        help="the light curtain reaches the safety controller on its own channel, not through the "
                             "robot's digital input: publish no LightGateTrigger")
    return parser


def main(argv: list[str] | None = None) -> int:
    """``python -m cobot_safety.ur_adapter``; a driver service missing at start exits 3, naming it."""
    try:
        return hosted_process(build_parser(), UrAdapterNode, argv)
    except DriverMissing as exc:
        print(f"ur_adapter: error: {exc}", file=sys.stderr)
        return EXIT_DRIVER_MISSING


if __name__ == "__main__":
    raise SystemExit(main())
