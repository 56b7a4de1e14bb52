"""A stand-in for the UR driver, shaped as its sources are (not the project's twin): the
io_and_status_controller's set_speed_slider (refusing values outside 0.01-1.0 with success
false) and set_io, the dashboard's Trigger services, io_states every cycle of a UR10 (125 Hz,
reliable volatile), safety_mode/robot_mode/robot_program_running latched (reliable,
transient-local, published only on change), speed_scaling in percent.

It prints "ready", then one JSON line per service call it gets, and follows the test's
orders on ur_standin/order (std_msgs/String): "curtain broken", "curtain clear", "scaling P"
(publish speed_scaling P, in percent, from now on), and how
to answer set_speed_slider from now on: "slider ok", "slider refuse" (as an inactive
controller does), "slider delay S" (answer after S seconds, as a robot that does not confirm).
"""

from __future__ import annotations

import json
import sys
import threading
import time

import rclpy
from rclpy.callback_groups import ReentrantCallbackGroup
from rclpy.executors import MultiThreadedExecutor
from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy
from std_msgs.msg import Bool, Float64, String
from std_srvs.srv import Trigger
from ur_dashboard_msgs.msg import RobotMode, SafetyMode
from ur_msgs.msg import Digital, IOStates
from ur_msgs.srv import SetIO, SetSpeedSliderFraction

LATCHED = QoSProfile(depth=1, reliability=ReliabilityPolicy.RELIABLE, durability=DurabilityPolicy.TRANSIENT_LOCAL)
SYSTEM_DEFAULT = QoSProfile(depth=10, reliability=ReliabilityPolicy.RELIABLE, durability=DurabilityPolicy.VOLATILE)
UR10_RATE_HZ = 125.0
CURTAIN_PIN = int(sys.argv[1]) if len(sys.argv) > 1 else 0  # its OSSD: high while clear


class Standin:
    def __init__(self) -> None:
        self.controller = rclpy.create_node("io_and_status_controller")
        self.dashboard = rclpy.create_node("dashboard_client")
        self.broadcaster = rclpy.create_node("speed_scaling_state_broadcaster")
        self.lock = threading.Lock()
        self.slider_behaviour = "ok"
        self.outputs = [False] * 18
        self.inputs = [True] * 18
        group = ReentrantCallbackGroup()
        c = self.controller
        c.create_service(SetSpeedSliderFraction, "~/set_speed_slider", self.set_speed_slider, callback_group=group)
        c.create_service(SetIO, "~/set_io", self.set_io, callback_group=group)
        for name in ("pause", "play", "stop", "unlock_protective_stop"):
            self.dashboard.create_service(Trigger, f"~/{name}", self.trigger(name), callback_group=group)
        self.io_states = c.create_publisher(IOStates, "~/io_states", SYSTEM_DEFAULT)
        c.create_publisher(SafetyMode, "~/safety_mode", LATCHED).publish(SafetyMode(mode=SafetyMode.NORMAL))
        c.create_publisher(RobotMode, "~/robot_mode", LATCHED).publish(RobotMode(mode=RobotMode.RUNNING))
        c.create_publisher(Bool, "~/robot_program_running", LATCHED).publish(Bool(data=True))
        self.scaling = self.broadcaster.create_publisher(Float64, "~/speed_scaling", SYSTEM_DEFAULT)
        c.create_timer(1.0 / UR10_RATE_HZ, self.publish_io)
        self.scaling_percent: float | None = None  # from the order "scaling P", then every 0.1 s
        self.broadcaster.create_timer(0.1, self.publish_scaling)
        c.create_subscription(String, "ur_standin/order", self.order, 10)

    def record(self, **event: object) -> None:
        with self.lock:
            print(json.dumps({"t": time.monotonic(), **event}), flush=True)

    def publish_io(self) -> None:
        msg = IOStates()
        msg.digital_in_states = [Digital(pin=p, state=s) for p, s in enumerate(self.inputs)]
        msg.digital_out_states = [Digital(pin=p, state=s) for p, s in enumerate(self.outputs)]
        self.io_states.publish(msg)

    def publish_scaling(self) -> None:
        if self.scaling_percent is not None:
            self.scaling.publish(Float64(data=self.scaling_percent))

    def order(self, msg: String) -> None:
        what, _, value = msg.data.partition(" ")
        if what == "curtain":
            self.inputs[CURTAIN_PIN] = value != "broken"
        elif what == "scaling":
            self.scaling_percent = float(value)
        elif what == "slider":
            self.slider_behaviour = value
        self.record(order=msg.data)

    def set_speed_slider(self, request, response):
        fraction = request.speed_slider_fraction
        behaviour = self.slider_behaviour
        self.record(call="set_speed_slider", fraction=fraction, behaviour=behaviour)
        if behaviour.startswith("delay"):
            time.sleep(float(behaviour.split()[1]))  # the robot does not confirm in time
        response.success = 0.01 <= fraction <= 1.0 and behaviour != "refuse"
        self.record(answered="set_speed_slider", fraction=fraction, success=response.success)
        return response

    def set_io(self, request, response):
        self.record(call="set_io", fun=request.fun, pin=request.pin, state=request.state)
        response.success = request.fun == SetIO.Request.FUN_SET_DIGITAL_OUT and 0 <= request.pin <= 17
        if response.success:
            self.outputs[request.pin] = request.state > 0.5
        return response

    def trigger(self, name: str):
        def serve(request, response):
            self.record(call=name)
            response.success = True
            return response
        return serve


def main() -> None:
    rclpy.init()
    standin = Standin()
    executor = MultiThreadedExecutor(num_threads=4)
    for node in (standin.controller, standin.dashboard, standin.broadcaster):
        executor.add_node(node)
    print("ready", flush=True)
    try:
        executor.spin()
    except KeyboardInterrupt:
        pass


if __name__ == "__main__":
    main()
