"""Looks at the stand-in through the ROS graph, as any other process on the domain would,
and prints what it saw as JSON: the DDS and ROS type names, the advertised type hash, the
offered durability, and the latched safety mode a late subscriber receives.
Exits 1 if the stand-in is not seen within argv[1] seconds."""

from __future__ import annotations

import json
import sys
import time

import rclpy
from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy
from ur_dashboard_msgs.msg import SafetyMode

NODE = "/io_and_status_controller"
TOPICS = (f"{NODE}/safety_mode", f"{NODE}/robot_mode", f"{NODE}/io_states")
SERVICE = f"{NODE}/set_speed_slider"


def main() -> int:
    timeout = float(sys.argv[1])
    rclpy.init()
    node = rclpy.create_node("ur_graph_probe")
    deadline = time.monotonic() + timeout

    def seen() -> bool:
        topics = dict(node.get_topic_names_and_types())
        services = dict(node.get_service_names_and_types())
        return all(t in topics for t in TOPICS) and SERVICE in services

    while not seen():
        if time.monotonic() >= deadline:
            print(f"expected {TOPICS} and {SERVICE} in the graph within {timeout:g} s", file=sys.stderr)
            return 1
        rclpy.spin_once(node, timeout_sec=0.05)

    received: list[int] = []
    latched = QoSProfile(depth=1, reliability=ReliabilityPolicy.RELIABLE,
                         durability=DurabilityPolicy.TRANSIENT_LOCAL)
    node.create_subscription(SafetyMode, TOPICS[0], lambda m: received.append(m.mode), latched)
    while not received and time.monotonic() < deadline:
        rclpy.spin_once(node, timeout_sec=0.05)

    publishers = {t: node.get_publishers_info_by_topic(t) for t in TOPICS}
    print(json.dumps({
        "dds_types": {name: kinds for name, kinds in node.get_topic_names_and_types(no_demangle=True)},
        "ros_types": dict(node.get_topic_names_and_types()),
        "service_types": dict(node.get_service_names_and_types()),
        "hashes": {t: [str(p.topic_type_hash) for p in infos] for t, infos in publishers.items()},
        "durability": {t: [p.qos_profile.durability.name for p in infos] for t, infos in publishers.items()},
        "latched_safety_mode": received,
    }))
    return 0


if __name__ == "__main__":
    sys.exit(main())
