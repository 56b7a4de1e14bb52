"""A stand-in for the UR driver's io_and_status_controller, shaped as its source is:
safety_mode, robot_mode and robot_program_running reliable and transient-local
(latched), io_states reliable and volatile, set_speed_slider refusing values
outside 0.01-1.0. It publishes the status once and serves until it is terminated."""

from __future__ import annotations

import rclpy
from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy
from std_msgs.msg import Bool
from ur_dashboard_msgs.msg import RobotMode, SafetyMode
from ur_msgs.msg import Digital, IOStates
from ur_msgs.srv import SetSpeedSliderFraction

LATCHED = QoSProfile(depth=1, reliability=ReliabilityPolicy.RELIABLE, durability=DurabilityPolicy.TRANSIENT_LOCAL)
STREAM = QoSProfile(depth=1, reliability=ReliabilityPolicy.RELIABLE, durability=DurabilityPolicy.VOLATILE)


def _set_speed_slider(request, response):
    response.success = 0.01 <= request.speed_slider_fraction <= 1.0
    return response


def main() -> None:
    rclpy.init()
    node = rclpy.create_node("io_and_status_controller")
    node.create_service(SetSpeedSliderFraction, "~/set_speed_slider", _set_speed_slider)
    io_states = node.create_publisher(IOStates, "~/io_states", STREAM)
    node.create_publisher(SafetyMode, "~/safety_mode", LATCHED).publish(SafetyMode(mode=SafetyMode.NORMAL))
    node.create_publisher(RobotMode, "~/robot_mode", LATCHED).publish(RobotMode(mode=RobotMode.RUNNING))
    node.create_publisher(Bool, "~/robot_program_running", LATCHED).publish(Bool(data=True))
    inputs = [Digital(pin=pin, state=False) for pin in range(18)]
    node.create_timer(0.1, lambda: io_states.publish(IOStates(digital_in_states=inputs)))
    print("ready", flush=True)
    rclpy.spin(node)


if __name__ == "__main__":
    main()
