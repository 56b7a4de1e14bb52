"""The robot node's UR face (``--face ur``): the Universal Robots driver's topics and services,
served by the robot twin, so that the ur_adapter drives it as it drives a real UR.

Names come from config/ur.yaml (driver), the wiring of the outputs into the robot's safety
inputs too.  What the calls do is cobot_twin.core.ur_face; here they become ROS: the services
change the face's state when they are served, and the robot's turn reads it.  QoS as the driver's
(its sources): io_states and speed_scaling reliable and volatile, the status topics latched
(reliable, transient-local) and published only on change, starting from a default message, so
that program_running false is not published until it has first been true.  The TCP pose is the
tcp_pose_broadcaster's, in the base frame; the ur_adapter makes the robot's location of it.

io_states and speed_scaling go out once per turn of the robot: every lockstep step, or every
tick of its live timer, which runs at the driver's controller cycle (timing.driver_rate: 125 Hz
on a UR10, whose driver publishes io_states every cycle).
"""

from __future__ import annotations

from typing import Any

from geometry_msgs.msg import PoseStamped
from std_msgs.msg import Bool, Float64
from std_srvs.srv import Trigger
from ur_dashboard_msgs.msg import RobotMode, SafetyMode
from ur_msgs.msg import Analog, Digital, IOStates
from ur_msgs.srv import SetIO, SetSpeedSliderFraction

from cobot_safety.encodings import SafetyMode as CellMode
from cobot_safety.qos import UR_LATCHED_QOS
from cobot_safety.ur_adapter.wiring import UrConfig
from cobot_twin.core.ur_face import UrFace, UrFaceState, UrReport

FACES = ("direct", "ur")  # the robot node's --face: the cell's robot/* channels, or the UR driver's


class UrFaceEndpoints:
    """The driver's endpoints on the robot node (a NodeCore) and the face's state behind them."""

    def __init__(self, node: Any, config: UrConfig) -> None:
        self.node = node
        self.face = UrFace(config.wiring)
        self.state: UrFaceState = self.face.initial()
        d = config.driver
        self.io = node.publisher(IOStates, d.io_states)
        self.scaling = node.publisher(Float64, d.speed_scaling)
        self.safety = node.publisher(SafetyMode, d.safety_mode, qos=UR_LATCHED_QOS)
        self.robot_mode = node.publisher(RobotMode, d.robot_mode, qos=UR_LATCHED_QOS)
        self.running = node.publisher(Bool, d.robot_program_running, qos=UR_LATCHED_QOS)
        self.tcp_pose = node.publisher(PoseStamped, d.tcp_pose)
        self.rate_hz = config.timing.driver_rate
        self.calls: list[str] = []  # every call served, in order (the summary's)
        host = node.host
        self.services = [
            host.create_service(SetSpeedSliderFraction, d.set_speed_slider, self._slider),
            host.create_service(SetIO, d.set_io, self._io),
            *(host.create_service(Trigger, name, self._trigger(what)) for what, name in
              (("pause", d.pause), ("play", d.play), ("stop", d.stop), ("unlock", d.unlock_protective_stop))),
        ]
        # the last published status: the driver compares with a default-constructed message
        self._last: tuple[int, int, bool] = (0, 0, False)

    # ------------------------------------------------------------ the services
    def _slider(self, request: Any, response: Any) -> Any:
        self.state, response.success = self.face.set_speed_slider(self.state, float(request.speed_slider_fraction))
        self.calls.append(f"set_speed_slider({request.speed_slider_fraction:g}): {response.success}")
        return response

    def _io(self, request: Any, response: Any) -> Any:
        self.state, response.success = self.face.set_io(self.state, int(request.fun), int(request.pin),
                                                        float(request.state))
        self.calls.append(f"set_io({request.fun}, {request.pin}, {request.state:g}): {response.success}")
        return response

    def _trigger(self, what: str) -> Any:
        act = {"pause": self.face.pause, "play": self.face.play, "stop": self.face.stop, "unlock": self.face.unlock}[what]

        def serve(request: Any, response: Any) -> Any:
            self.state, response.success = act(self.state)
            response.message = f"{what}: {'done' if response.success else 'refused (safeguard stop input active)'}"
            self.calls.append(f"{what}: {response.success}")
            return response

        return serve

    # ------------------------------------------------------------ the robot's turn
    def motion(self) -> tuple[CellMode, float]:
        return self.face.motion(self.state)

    def publish(self, tcp_in_base: Any, orientation: Any) -> None:
        """Every turn: io_states, speed_scaling and the TCP pose (base frame); the status on change."""
        pose = PoseStamped()
        pose.header.stamp, pose.header.frame_id = self.node.stamp(), "base"
        p, q = pose.pose.position, pose.pose.orientation
        p.x, p.y, p.z = (float(v) for v in tcp_in_base)
        q.x, q.y, q.z, q.w = (float(v) for v in orientation)
        self.tcp_pose.publish(pose)
        report = self.face.report(self.state)
        self.io.publish(_io_states(self.face.digital_inputs(curtain_clear=True), report))
        self.scaling.publish(Float64(data=float(report.speed_scaling_percent)))
        safety, mode, running = int(report.safety_mode), int(report.robot_mode), report.program_running
        last_safety, last_mode, last_running = self._last
        if safety != last_safety:
            self.safety.publish(SafetyMode(mode=safety))
        if mode != last_mode:
            self.robot_mode.publish(RobotMode(mode=mode))
        if running != last_running:
            self.running.publish(Bool(data=running))
        self._last = (safety, mode, running)

    def summary(self) -> dict[str, Any]:
        report = self.face.report(self.state)
        return {"ur_safety_mode": report.safety_mode.name, "ur_program_running": report.program_running,
                "ur_slider": self.state.slider, "ur_calls": self.calls}


def _io_states(inputs: tuple[bool, ...], report: UrReport) -> IOStates:
    """As the driver fills it: 18 digital inputs and outputs, 2 analog each, flag_states empty."""
    msg = IOStates()
    msg.digital_in_states = [Digital(pin=p, state=s) for p, s in enumerate(inputs)]
    msg.digital_out_states = [Digital(pin=p, state=s) for p, s in enumerate(report.outputs)]
    msg.analog_in_states = [Analog(pin=p, domain=Analog.VOLTAGE, state=0.0) for p in range(2)]
    msg.analog_out_states = [Analog(pin=p, domain=Analog.VOLTAGE, state=0.0) for p in range(2)]
    return msg
